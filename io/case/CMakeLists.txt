# Case files (TOML): a small schema engine, the case schema and the typed builder.
add_library(mtsflow_io_case
  problems.cpp
  schema.cpp
  schema_validate.cpp
  schema_markdown.cpp
  case_schema.cpp
  case.cpp
  case_rom.cpp
)
# mtsflow_flow: FlowSpec holds the flow options as the engine's enumerations, parsed by its names.
target_link_libraries(mtsflow_io_case PUBLIC mtsflow_engine mtsflow_flow tomlplusplus::tomlplusplus
                      PRIVATE mtsflow_options)

# Regenerates the reference part of docs/case-format.md from the schema.
add_executable(mtsflow_case_doc case_doc_main.cpp)
target_link_libraries(mtsflow_case_doc PRIVATE mtsflow_io_case mtsflow_options)
