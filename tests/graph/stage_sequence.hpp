#pragma once
// Shared by the graph tests: the names of stages in the order they ran (stages may run on any
// thread).
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

#include "graph/stage_graph.hpp"

namespace mtsflow::graph::test {

struct Sequence {
  std::mutex mutex;
  std::vector<std::string> names;
  StageGraph::Body record(std::string name) {
    return [this, name = std::move(name)] {
      const std::lock_guard lock(mutex);
      names.push_back(name);
    };
  }
  /// Where the `occurrence`-th run of a stage stands in the order, or -1.
  std::ptrdiff_t at(const std::string& name, int occurrence = 0) const {
    int seen = 0;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name && seen++ == occurrence) return static_cast<std::ptrdiff_t>(k);
    return -1;
  }
};

}  // namespace mtsflow::graph::test
