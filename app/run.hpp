// The `keel run` and `keel check` commands: scene → Simulation → output folder.
// Exit status: 0 done, 2 bad input, 3 numerical failure.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/preflight.hpp"

namespace keel {

struct RunOptions {
  std::string scene;               // empty: the built-in default (dam break)
  std::string out;                 // empty: out/<scene name>
  std::vector<std::string> sets;   // KEY=VALUE overrides
  int threads = 0;                 // 0: OpenMP default
  bool progress = true;            // progress line when stderr is a terminal
  PreflightLimits limits;          // --max-memory, --max-steps
  std::string command_line;
};

int run_scene(const RunOptions& opt);
int check_scene(const RunOptions& opt);

// Prints "keel: error: MESSAGE" to stderr and returns 2, the exit status of bad input.
int report_bad_input(const std::exception& e);

}  // namespace keel
