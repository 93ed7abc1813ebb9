#pragma once
// A parallel sum whose bits do not depend on the thread count: the range is cut into fixed
// blocks (independent of the number of threads), each block is summed in order in parallel, and
// the block sums are added in order.
#include <tbb/parallel_for.h>

#include <cstddef>
#include <vector>

namespace mtsflow {

template <class Term>
double deterministic_sum(std::size_t n, const Term& term, std::size_t block = 4096) {
  const std::size_t blocks = (n + block - 1) / block;
  std::vector<double> partial(blocks, 0.0);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    double s = 0.0;
    const std::size_t end = std::min(n, (b + 1) * block);
    for (std::size_t k = b * block; k < end; ++k) s += term(k);
    partial[b] = s;
  });
  double total = 0.0;
  for (double p : partial) total += p;
  return total;
}

}  // namespace mtsflow
