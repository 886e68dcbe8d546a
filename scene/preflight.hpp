// The pre-flight estimate of a scene: particle count, memory, time step, step count and output
// size, from its geometry and numbers alone, before anything is allocated. `keel check` prints
// it, `keel run` writes it to run.json, and both refuse a scene whose estimate exceeds the limits
// (a dx or a domain that would exhaust memory, a CFL or t_end that would never finish).
#pragma once
#include <string>

#include "coupling/scene.hpp"

namespace keel {

struct Preflight {
  // estimates in double: a hostile scene's counts exceed every integer type
  double fluid_particles = 0, wall_particles = 0, body_particles = 0;
  double cells = 0;            // of the cell list, over the domain
  double memory_bytes = 0;     // particles and cells
  double dt = 0;               // s, the smallest of the limits known before the run
  std::string dt_limit;        // which: "fixed", "acoustic", "force" (gravity) or "viscous"
  double steps = 0;            // t_end / dt
  double snapshots = 0;
  double output_bytes = 0;     // snapshots and series.csv

  double particles() const { return fluid_particles + wall_particles + body_particles; }
};

// Refusal thresholds; 0 means the default.
struct PreflightLimits {
  double max_memory_bytes = 0;  // default: kMemoryShare of the machine's physical memory
  double max_steps = 0;         // default: kMaxSteps
};

inline constexpr double kBytesPerParticle = 300;  // measured: docs/benchmarks.md
inline constexpr double kBytesPerCell = 8;        // the cell list's start and count entries
inline constexpr double kMemoryShare = 0.5;
inline constexpr double kMaxSteps = 1e8;

Preflight estimate(const Scene& s);

// Throws SceneError naming the file, the numbers and the limit when the estimate exceeds it.
void check_limits(const Scene& s, const Preflight& e, const PreflightLimits& limits);

double physical_memory_bytes();

// "4814 particles (...), 1.4 MB, dt 2.1e-05 s (acoustic), 47600 steps, 34 snapshots, output 9.1 MB"
std::string describe(const Preflight& e);

// The estimate as a JSON object, for run.json.
std::string preflight_json(const Preflight& e);

}  // namespace keel
