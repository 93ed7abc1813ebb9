#pragma once
// Internal to io/hdf5: validation of checkpoint entry names.
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mtsflow::io::detail {

/// Throws std::invalid_argument naming the entry when name is not a valid checkpoint name.
void check_checkpoint_name(std::string_view kind, const std::string& name);

/// Checks every name of one kind, and that no name is also a group prefix of another ("a", "a/b").
template <class Map>
void check_checkpoint_names(std::string_view kind, const Map& entries) {
  for (const auto& [name, value] : entries) {
    check_checkpoint_name(kind, name);
    for (std::size_t slash = name.find('/'); slash != std::string::npos;
         slash = name.find('/', slash + 1)) {
      if (entries.contains(name.substr(0, slash)))
        throw std::invalid_argument("checkpoint " + std::string(kind) + " '" +
                                    name.substr(0, slash) + "' is also a group of '" + name + "'");
    }
  }
}

}  // namespace mtsflow::io::detail
