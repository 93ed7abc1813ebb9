#Pointwise numerical cores of the flow solver(docs / theory / flow - numerics.md) : ideal gas and
#states(paper Eq.1 - 3), the five inviscid flux schemes, flux Jacobians, limiters, boundary
#states.Most of it is header - only so that the edge loops inline it.
add_library(mtsflow_flow boundary_state.cpp flux_scheme.cpp)
    target_link_libraries(mtsflow_flow PUBLIC mtsflow_engine PRIVATE mtsflow_options)
