// `keel bench`: the default dam break refined to a given particle count, stepped without output;
// prints particle-steps per second, the share of each phase of the step and the peak memory
// per particle, as one JSON line (bench/run_bench.sh runs it over sizes and thread counts).
#pragma once
#include <string>
#include <vector>

namespace keel {

struct BenchOptions {
  long particles = 40000;  // fluid particles wanted
  int threads = 0;         // 0: OpenMP default
  long steps = 0;          // 0: about 2e7 particle-steps
  std::vector<std::string> sets;  // scene overrides, KEY=VALUE (e.g. time.integrator="verlet")
};

int bench(const BenchOptions& opt);

}  // namespace keel
