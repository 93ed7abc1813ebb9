#include "engine/mesh/renumber.hpp"

#include <algorithm>
#include <numeric>

namespace mtsflow::mesh {
namespace {

struct Graph {
  std::vector<std::int64_t> first;
  std::vector<Index> adj;  // neighbours of each vertex sorted by (degree, id)
  std::vector<Index> degree;
};

Graph make_graph(const EdgeList& edges, Index n) {
  Graph g;
  g.degree = vertex_degrees(edges, n);
  g.first.assign(static_cast<std::size_t>(n) + 1, 0);
  for (Index v = 0; v < n; ++v) g.first[v + 1] = g.first[v] + g.degree[v];
  g.adj.resize(static_cast<std::size_t>(g.first[n]));
  std::vector<std::int64_t> next(g.first.begin(), g.first.end() - 1);
  for (Index e = 0; e < edges.size(); ++e) {
    g.adj[next[edges.i[e]]++] = edges.j[e];
    g.adj[next[edges.j[e]]++] = edges.i[e];
  }
  for (Index v = 0; v < n; ++v)
    std::sort(g.adj.begin() + g.first[v], g.adj.begin() + g.first[v + 1], [&](Index a, Index b) {
      return g.degree[a] != g.degree[b] ? g.degree[a] < g.degree[b] : a < b;
    });
  return g;
}

/// Breadth-first level structure from root; returns the vertices in visiting order and the
/// number of levels. `mark` holds the current stamp of visited vertices.
std::pair<std::vector<Index>, int> bfs(const Graph& g, Index root, std::vector<int>& mark,
                                       int stamp, std::vector<Index>* last_level) {
  std::vector<Index> order{root};
  mark[root] = stamp;
  std::size_t level_begin = 0;
  int levels = 0;
  while (level_begin < order.size()) {
    const std::size_t level_end = order.size();
    ++levels;
    for (std::size_t k = level_begin; k < level_end; ++k) {
      const Index v = order[k];
      for (auto a = g.first[v]; a < g.first[v + 1]; ++a)
        if (mark[g.adj[a]] != stamp) {
          mark[g.adj[a]] = stamp;
          order.push_back(g.adj[a]);
        }
    }
    if (order.size() == level_end && last_level)
      last_level->assign(order.begin() + static_cast<std::ptrdiff_t>(level_begin),
                         order.begin() + static_cast<std::ptrdiff_t>(level_end));
    level_begin = level_end;
  }
  return {std::move(order), levels};
}

Index pseudo_peripheral(const Graph& g, Index start, std::vector<int>& mark, int& stamp) {
  Index root = start;
  std::vector<Index> last;
  int levels = bfs(g, root, mark, ++stamp, &last).second;
  for (int iter = 0; iter < 16; ++iter) {
    const Index candidate = *std::min_element(last.begin(), last.end(), [&](Index a, Index b) {
      return g.degree[a] != g.degree[b] ? g.degree[a] < g.degree[b] : a < b;
    });
    std::vector<Index> next_last;
    const int next_levels = bfs(g, candidate, mark, ++stamp, &next_last).second;
    if (next_levels <= levels) break;
    root = candidate;
    levels = next_levels;
    last = std::move(next_last);
  }
  return root;
}

}  // namespace

std::vector<Index> rcm_permutation(const EdgeList& edges, Index n) {
  const Graph g = make_graph(edges, n);
  std::vector<int> mark(n, 0);
  std::vector<char> placed(n, 0);
  int stamp = 0;
  std::vector<Index> order;
  order.reserve(n);
  // Components in ascending order of their smallest-degree vertex, ties by id.
  std::vector<Index> by_degree(n);
  std::iota(by_degree.begin(), by_degree.end(), 0);
  std::stable_sort(by_degree.begin(), by_degree.end(),
                   [&](Index a, Index b) { return g.degree[a] < g.degree[b]; });
  for (Index start : by_degree) {
    if (placed[start]) continue;
    const Index root = pseudo_peripheral(g, start, mark, stamp);
    auto [component, levels] = bfs(g, root, mark, ++stamp, nullptr);
    (void)levels;
    for (Index v : component) placed[v] = 1;
    order.insert(order.end(), component.begin(), component.end());
  }
  std::reverse(order.begin(), order.end());
  std::vector<Index> new_of_old(n);
  for (Index k = 0; k < n; ++k) new_of_old[order[k]] = k;
  return new_of_old;
}

RenumberReport renumber_rcm(Mesh& mesh) {
  RenumberReport report;
  const EdgeList before = extract_edges(mesh);
  report.bandwidth_before = bandwidth(before);
  mesh.permute_points(rcm_permutation(before, mesh.point_count()));

  std::vector<Index> lowest(mesh.cell_count());
  for (Index c = 0; c < mesh.cell_count(); ++c) {
    const auto v = mesh.cell(c);
    lowest[c] = *std::min_element(v.begin(), v.end());
  }
  std::vector<Index> order(mesh.cell_count());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](Index a, Index b) { return lowest[a] < lowest[b]; });
  mesh.reorder_cells(order);
  report.bandwidth_after = bandwidth(extract_edges(mesh));
  return report;
}

}  // namespace mtsflow::mesh
