#include "io/gmsh/gmsh_read.hpp"

#include <gmsh.h>

#include <fstream>
#include <string>

#include "io/gmsh/gmsh_model.hpp"
#include "io/gmsh/gmsh_session.hpp"

namespace mtsflow::io {
namespace {

// Gmsh's open() guesses the format from the content and would run anything else as a .geo script
// (which can call the shell), so only files that start like a .msh file are handed to it.
void check_msh_header(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(name + ": no such mesh file");
  if (!std::filesystem::is_regular_file(file, ec)) throw InputError(name + ": not a regular file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name + ": cannot open the mesh file for reading");
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) break;
  }
  if (line != "$MeshFormat") {
    throw InputError(name + ": not a Gmsh .msh file (expected $MeshFormat on the first line)");
  }
}

}  // namespace

mesh::Mesh read_msh(const std::filesystem::path& file) {
  check_msh_header(file);
  const std::string name = file.string();
  GmshSession session;
  gmsh_guard(name + ": Gmsh cannot read the file (truncated or corrupt?)",
             [&] { gmsh::open(name); });
  if (const std::string errors = session.logged_errors(); !errors.empty()) {
    throw InputError(name + ": Gmsh cannot read the file (truncated or corrupt?): " + errors);
  }
  return mesh_from_gmsh_model(session, name);
}

}  // namespace mtsflow::io
