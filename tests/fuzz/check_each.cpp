// keel_check_each: runs `keel check` (keel::check_scene) on many scenes, each in a forked child
// with a time limit, for the scene fuzzer (tests/fuzz/fuzz_scenes.py). One fork per scene keeps
// the crash isolation of a process per mutant without paying the executable's start-up (its
// shared libraries) each time. Input, one scene per line: the scene file, then --set specs,
// tab-separated. Output, one line each: the exit status, "signal N", or "timeout".
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "app/run.hpp"

namespace {

keel::RunOptions options(const std::string& line) {
  keel::RunOptions opt;
  std::istringstream fields(line);
  std::getline(fields, opt.scene, '\t');
  for (std::string spec; std::getline(fields, spec, '\t');) opt.sets.push_back(spec);
  return opt;
}

// The child: output to /dev/null, killed by SIGALRM after `seconds`.
[[noreturn]] void check_in_child(const keel::RunOptions& opt, unsigned seconds) {
  const int null = open("/dev/null", O_WRONLY);
  dup2(null, STDOUT_FILENO);
  dup2(null, STDERR_FILENO);
  alarm(seconds);
  _exit(keel::check_scene(opt));
}

std::string outcome(int status) {
  if (WIFEXITED(status)) return std::to_string(WEXITSTATUS(status));
  if (WTERMSIG(status) == SIGALRM) return "timeout";
  return "signal " + std::to_string(WTERMSIG(status));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: keel_check_each SCENES_FILE TIMEOUT_SECONDS\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  const unsigned seconds = static_cast<unsigned>(std::atoi(argv[2]));
  for (std::string line; std::getline(in, line);) {
    const keel::RunOptions opt = options(line);
    std::cout.flush();
    const pid_t child = fork();
    if (child == 0) check_in_child(opt, seconds);
    int status = 0;
    waitpid(child, &status, 0);
    std::cout << outcome(status) << '\n';
  }
  return 0;
}
