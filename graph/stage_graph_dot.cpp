// Graphviz DOT of a StageGraph: plain stages are boxes, nested graphs clusters holding their
// stages (ids are paths of stage indices: s3_0 is stage 0 of the graph nested in stage 3), and an
// edge into or out of a cluster is drawn to the inner graph's first or from its last stage,
// clipped at the cluster's border (compound=true with lhead / ltail).
#include <sstream>

#include "graph/stage_graph.hpp"
#include "graph/stage_graph_detail.hpp"

namespace mtsflow::graph {
namespace {

std::string escaped(const std::string& s) {
  std::string e;
  for (char c : s) {
    if (c == '"' || c == '\\') e += '\\';
    e += c;
  }
  return e;
}

void write_totals(std::ostream& os, const StageTiming& t) {
  os << t.calls << " calls, " << t.seconds << " s";
}

void write_edge(std::ostream& os, const std::string& indent, const std::string& tail,
                const std::string& head, std::string attributes, const std::string& ltail,
                const std::string& lhead) {
  const auto append = [&](const std::string& a) {
    attributes += (attributes.empty() ? "" : ", ") + a;
  };
  if (!ltail.empty()) append("ltail=" + ltail);
  if (!lhead.empty()) append("lhead=" + lhead);
  os << indent << tail << " -> " << head;
  if (!attributes.empty()) os << " [" << attributes << "]";
  os << ";\n";
}

}  // namespace

std::string StageGraph::dot() const {
  std::ostringstream os;
  os << "digraph \"" << escaped(name_) << "\" {\n  rankdir=LR;\n  compound=true;\n"
     << "  node [shape=box];\n";
  write_dot(os, "s", "  ");
  os << "}\n";
  return os.str();
}

// Stage 0 has no dependency, so it is always one of a graph's first stages; the last stage has
// no successor, so it is always one of its last.
std::string StageGraph::first_node(std::size_t k, const std::string& prefix,
                                   std::string* cluster) const {
  const std::string id = prefix + std::to_string(k);
  const StageGraph* inner = stages_[k]->inner;
  if (!inner) return id;
  if (cluster->empty()) *cluster = "cluster_" + id;
  return inner->stages_.empty() ? id + "_empty" : inner->first_node(0, id + "_", cluster);
}

std::string StageGraph::last_node(std::size_t k, const std::string& prefix,
                                  std::string* cluster) const {
  const std::string id = prefix + std::to_string(k);
  const StageGraph* inner = stages_[k]->inner;
  if (!inner) return id;
  if (cluster->empty()) *cluster = "cluster_" + id;
  return inner->stages_.empty() ? id + "_empty"
                                : inner->last_node(inner->stages_.size() - 1, id + "_", cluster);
}

void StageGraph::write_dot(std::ostream& os, const std::string& prefix,
                           const std::string& indent) const {
  for (std::size_t k = 0; k < stages_.size(); ++k) {
    const Stage& s = *stages_[k];
    const std::string id = prefix + std::to_string(k);
    if (!s.inner) {
      os << indent << id << " [label=\"" << escaped(s.timing.name) << "\\n";
      write_totals(os, s.timing);
      os << "\"];\n";
      continue;
    }
    const StageGraph& inner = *s.inner;
    os << indent << "subgraph cluster_" << id << " {\n"
       << indent << "  label=\"" << escaped(s.timing.name) << "\\n";
    if (s.repeat) os << "repeat until converged: " << s.runs << " runs in the last firing\\n";
    write_totals(os, s.timing);
    os << "\";\n" << indent << (s.repeat ? "  style=rounded;\n" : "  style=solid;\n");
    if (inner.stages_.empty()) os << indent << "  " << id << "_empty [shape=point];\n";
    inner.write_dot(os, id + "_", indent + "  ");
    if (s.repeat && !inner.stages_.empty()) {
      // The loop: dashed back edges from the body's last stages to its first.
      std::vector<bool> followed(inner.stages_.size(), false);
      for (const auto& t : inner.stages_)
        for (const After& a : t->after) followed[a.stage] = true;
      for (std::size_t j = 0; j < inner.stages_.size(); ++j) {
        if (followed[j]) continue;
        for (std::size_t i = 0; i < inner.stages_.size(); ++i) {
          if (!inner.stages_[i]->after.empty()) continue;
          std::string ltail, lhead;
          const std::string tail = inner.last_node(j, id + "_", &ltail);
          const std::string head = inner.first_node(i, id + "_", &lhead);
          write_edge(os, indent + "  ", tail, head,
                     "style=dashed, constraint=false, label=\"repeat\"", ltail, lhead);
        }
      }
    }
    os << indent << "}\n";
  }
  for (std::size_t k = 0; k < stages_.size(); ++k)
    for (const After& a : stages_[k]->after) {
      std::string ltail, lhead;
      const std::string tail = last_node(static_cast<std::size_t>(a.stage), prefix, &ltail);
      const std::string head = first_node(k, prefix, &lhead);
      write_edge(os, indent, tail, head, a.data.empty() ? "" : "label=\"" + escaped(a.data) + "\"",
                 ltail, lhead);
    }
}

}  // namespace mtsflow::graph
