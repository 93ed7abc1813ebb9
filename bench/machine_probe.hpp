#pragma once
// What the machine gives a benchmark, measured rather than assumed (bench_flow.cpp):
//  - compute_copies_s(copies): wall time of `copies` identical compute-bound loops run at once,
//    each on its own TBB thread (16 independent multiply-add chains: the FP pipes are busy, so a
//    second "core" that is an SMT sibling or an oversubscribed vCPU shows up as a factor < 2);
//  - copy_s(bytes, threads): wall time of one memcpy of `bytes`, split into 64 blocks over the
//    threads (glibc uses non-temporal stores at this size, so every byte is read once and
//    written once: the traffic is 2 x bytes, the STREAM "copy" convention);
//  - resident memory from /proc/self/status (VmRSS, VmHWM), and a reset of the peak (VmHWM) to
//    the current resident size by writing 5 to /proc/self/clear_refs (Linux >= 4.0).
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace mtsflow::bench {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// One copy of the compute-bound loop: 16 independent chains x <- a x + b, `steps` long each.
[[gnu::noinline]] inline double compute_loop(std::int64_t steps) {
  double x[16];
  for (int k = 0; k < 16; ++k) x[k] = 1.0 + 0.01 * k;
  const double a = 0.999999, b = 1e-6;  // x stays near 1: no overflow, no denormals
  for (std::int64_t s = 0; s < steps; ++s)
    for (double& v : x) v = a * v + b;
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum;
}

constexpr std::int64_t compute_steps = std::int64_t{1} << 26;

/// Wall time of `copies` (1 or 2) compute loops started together. With two, each waits for the
/// other to start before computing, so the two cannot run one after the other on one thread.
inline double compute_copies_s(int copies, double* sink) {
  if (copies == 1) {
    const auto t0 = std::chrono::steady_clock::now();
    *sink += compute_loop(compute_steps);
    return seconds_since(t0);
  }
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
  std::atomic<int> started{0};
  double result[2] = {0.0, 0.0};
  const auto body = [&](int k) {
    started.fetch_add(1);
    while (started.load() < 2) std::this_thread::yield();
    result[k] = compute_loop(compute_steps);
  };
  const auto t0 = std::chrono::steady_clock::now();
  tbb::parallel_invoke([&] { body(0); }, [&] { body(1); });
  const double t = seconds_since(t0);
  *sink += result[0] + result[1];
  return t;
}

/// Wall time of one copy src -> dst (same size) with `threads` threads.
inline double copy_s(const std::vector<char>& src, std::vector<char>& dst, int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(threads));
  constexpr std::size_t blocks = 64;
  const std::size_t block = src.size() / blocks;
  const auto t0 = std::chrono::steady_clock::now();
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, blocks, 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t k = r.begin(); k != r.end(); ++k)
          std::memcpy(dst.data() + k * block, src.data() + k * block, block);
      },
      tbb::simple_partitioner{});
  return seconds_since(t0);
}

/// 2 t1 / t2 from the best of `pairs` interleaved runs of one copy (t1) and of two copies at
/// once (t2): 2 when the second core is a whole core. The best time of each filters out the
/// moments when another process (or another guest on the host) took a core.
inline double measure_second_core_factor(int pairs, double* sink) {
  double t1 = 1e300, t2 = 1e300;
  for (int k = 0; k < pairs; ++k) {
    t1 = std::min(t1, compute_copies_s(1, sink));
    t2 = std::min(t2, compute_copies_s(2, sink));
  }
  return 2.0 * t1 / t2;
}

constexpr std::size_t copy_bytes = std::size_t{256} << 20;  // 256 MiB per buffer

/// Read + write bandwidth (bytes/s, 2 x copied bytes / time) of the best of `runs` copies.
inline double measure_copy_bandwidth(int threads, int runs = 5) {
  std::vector<char> src(copy_bytes, 1), dst(copy_bytes, 0);  // touched: no page faults timed
  double best = 1e300;
  for (int k = 0; k < runs; ++k) best = std::min(best, copy_s(src, dst, threads));
  return 2.0 * static_cast<double>(copy_bytes) / best;
}

/// A /proc/self/status field in bytes (its value is in kB), or 0.
inline double proc_status_bytes(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field + ":", 0) == 0) return 1024.0 * std::stod(line.substr(field.size() + 1));
  return 0.0;
}
inline double resident_bytes() {
  return proc_status_bytes("VmRSS");
}
inline double peak_resident_bytes() {
  return proc_status_bytes("VmHWM");
}
/// Resets VmHWM to the current VmRSS; false where the kernel does not allow it.
inline bool reset_peak_resident() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

}  // namespace mtsflow::bench
