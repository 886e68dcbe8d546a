// Child processes of `keel batch`: commands started without a shell (fork and exec), stdin from
// /dev/null, stdout and stderr into files, each sent SIGTERM if the batch dies; polled rather
// than waited for, so a SIGINT or SIGTERM to the batch is seen at once and the batch can stop its
// children and write its summary.
#pragma once
#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace keel {

// While one exists, SIGINT and SIGTERM are noted instead of killing the process; the previous
// handlers come back when it goes. Children start with the default handlers (exec resets them).
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  int received() const;  // 0, or the number of the first stop signal received

 private:
  struct sigaction old_int_{}, old_term_{};
};

struct EndedChild {
  std::size_t tag;  // what the caller started it for
  int exit_status;  // its exit code, or 128 + N if signal N ended it (as shells report it)
  double seconds;   // from start to end
};

class ChildProcesses {
 public:
  // Runs `program` with `argv` (argv[0] included). Throws OutputError if it cannot fork; a
  // program that cannot be run ends with exit status 127.
  void start(std::size_t tag, const std::string& program, const std::vector<std::string>& argv,
             const std::string& stdout_path, const std::string& stderr_path);
  std::size_t running() const { return children_.size(); }

  // Returns once some children have ended (and returns those), none is running, or a stop
  // signal has been received.
  std::vector<EndedChild> wait_for_some(const StopSignals& stop);

  // Sends SIGTERM to every running child and waits for each.
  std::vector<EndedChild> terminate_all();

 private:
  struct Child {
    std::size_t tag;
    pid_t pid;
    std::chrono::steady_clock::time_point start;
  };
  std::vector<EndedChild> reap(bool block);
  std::vector<Child> children_;
};

}  // namespace keel
