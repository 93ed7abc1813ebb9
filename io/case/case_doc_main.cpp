// Rewrites the generated part of docs/case-format.md from the case schema:
//   mtsflow_case_doc [docs/case-format.md]
#include <fstream>
#include <iostream>
#include <sstream>

#include "engine/core/error.hpp"
#include "io/case/case_schema.hpp"

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : MTSFLOW_SOURCE_DIR "/docs/case-format.md";
  std::ostringstream old;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      std::cerr << path << ": cannot read\n";
      return 1;
    }
    old << in.rdbuf();
  }
  try {
    const std::string updated =
        mtsflow::io::schema::splice_generated(old.str(), mtsflow::io::case_schema_markdown());
    std::ofstream(path, std::ios::binary) << updated;
  } catch (const mtsflow::InputError& e) {
    std::cerr << path << ": " << e.what() << "\n";
    return 1;
  }
  std::cout << "updated " << path << "\n";
  return 0;
}
