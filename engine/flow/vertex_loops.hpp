#pragma once
// The parallel loops of the flow solver's stages: over all vertices, over the vertices of one
// colour of the vertex colouring (no two of which share an edge), and over the edges of one edge
// colour. Each iteration writes only its own vertex (or, per edge colour, its own two vertices),
// so the results do not depend on the thread count or the partition.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <span>
#include <type_traits>

#include "engine/flow/flow_geometry.hpp"

namespace mtsflow::flow {

/// body(v) for v in [0, n), in parallel chunks of `grain`.
template <class Body>
void for_vertices(std::size_t n, const Body& body, std::size_t grain = 2048) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v) body(v);
                    });
}

/// body(v) for v in [0, n) in parallel chunks, each returning false where v fails a check; the
/// smallest failing v (whatever the partition), or no_vertex.
inline constexpr std::size_t no_vertex = std::numeric_limits<std::size_t>::max();
template <class Body>
std::size_t first_failing_vertex(std::size_t n, const Body& body, std::size_t grain = 2048) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, grain), no_vertex,
      [&](const tbb::blocked_range<std::size_t>& r, std::size_t first) {
        for (std::size_t v = r.begin(); v != r.end(); ++v)
          if (!body(v)) first = std::min(first, v);
        return first;
      },
      [](std::size_t a, std::size_t b) { return std::min(a, b); });
}

/// A vertex and its partner across the span of a quasi-2-D grid (FlowSolver's quasi_2d).
using SpanPair = std::array<mesh::Index, 2>;

/// Both vertices of every pair get the pair's mean of a (a number or an array of numbers per
/// vertex), the pairs in parallel (each writes only its own two vertices).
template <class T>
void average_pairs(std::span<const SpanPair> pairs, std::span<T> a) {
  for_vertices(pairs.size(), [&](std::size_t k) {
    T& x = a[static_cast<std::size_t>(pairs[k][0])];
    T& y = a[static_cast<std::size_t>(pairs[k][1])];
    if constexpr (std::is_arithmetic_v<T>) {
      x = y = 0.5 * (x + y);
    } else {
      for (std::size_t q = 0; q < x.size(); ++q) x[q] = y[q] = 0.5 * (x[q] + y[q]);
    }
  });
}

/// body(v) for the vertices of colour c, in parallel.
template <class Body>
void for_colour(const FlowGeometry& g, int c, const Body& body, std::size_t grain = 1024) {
  const std::span<const mesh::Index> vs = g.vertex_colours.vertices_of(c);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vs.size(), grain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t k = r.begin(); k != r.end(); ++k)
                        body(static_cast<std::size_t>(vs[k]));
                    });
}

/// body(e) for every edge, colour by colour in ascending order (the edges of one colour in
/// parallel).
template <class Body>
void for_edges_by_colour(const FlowGeometry& g, const Body& body, std::size_t grain = 2048) {
  for (int colour = 0; colour < g.edge_colours.colour_count(); ++colour) {
    const std::span<const mesh::Index> edges = g.edge_colours.edges_of(colour);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, edges.size(), grain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t k = r.begin(); k != r.end(); ++k)
                          body(static_cast<std::size_t>(edges[k]));
                      });
  }
}

}  // namespace mtsflow::flow
