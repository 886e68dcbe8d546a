// Child processes of keel batch; see child_processes.hpp.
#include "app/child_processes.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <thread>

#include "io/output.hpp"

extern char** environ;

namespace keel {
namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop_signal = 0;

void note_stop_signal(int signal) {
  if (g_stop_signal == 0) g_stop_signal = signal;
}

int exit_status_of(int wait_status) {
  if (WIFEXITED(wait_status)) return WEXITSTATUS(wait_status);
  return 128 + (WIFSIGNALED(wait_status) ? WTERMSIG(wait_status) : 0);
}

// In the child, between fork and exec (async-signal-safe calls only): `fd` from `path`.
bool redirect(int fd, const char* path, int flags) {
  const int opened = open(path, flags, 0644);
  if (opened < 0) return false;
  const bool ok = dup2(opened, fd) >= 0;
  close(opened);
  return ok;
}

}  // namespace

StopSignals::StopSignals() {
  g_stop_signal = 0;
  struct sigaction action{};
  action.sa_handler = note_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &old_int_);
  sigaction(SIGTERM, &action, &old_term_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

int StopSignals::received() const { return g_stop_signal; }

void ChildProcesses::start(std::size_t tag, const std::string& program, const std::vector<std::string>& argv,
                           const std::string& stdout_path, const std::string& stderr_path) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  constexpr int kWrite = O_WRONLY | O_CREAT | O_TRUNC;
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw OutputError("cannot start " + program + ": " + std::strerror(errno));
  if (pid == 0) {
    // a batch killed outright (SIGKILL) takes its runs with it: each gets SIGTERM, which ends a
    // run after its current step; a batch already gone before prctl leaves the child to itself
    if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || getppid() != parent) _exit(127);
    if (!redirect(STDIN_FILENO, "/dev/null", O_RDONLY) || !redirect(STDOUT_FILENO, stdout_path.c_str(), kWrite) ||
        !redirect(STDERR_FILENO, stderr_path.c_str(), kWrite))
      _exit(127);
    execve(program.c_str(), args.data(), environ);
    _exit(127);
  }
  children_.push_back({tag, pid, Clock::now()});
}

std::vector<EndedChild> ChildProcesses::reap(bool block) {
  std::vector<EndedChild> ended;
  for (auto child = children_.begin(); child != children_.end();) {
    int status = 0;
    const pid_t done = waitpid(child->pid, &status, block ? 0 : WNOHANG);
    if (done == 0 || (done < 0 && errno == EINTR)) {
      ++child;
      continue;
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - child->start).count();
    ended.push_back({child->tag, done > 0 ? exit_status_of(status) : 128, seconds});
    child = children_.erase(child);
  }
  return ended;
}

std::vector<EndedChild> ChildProcesses::wait_for_some(const StopSignals& stop) {
  // a run lasts seconds to hours: polling every 20 ms costs nothing and never misses a signal
  constexpr auto kPoll = std::chrono::milliseconds(20);
  for (;;) {
    std::vector<EndedChild> ended = reap(false);
    if (!ended.empty() || children_.empty() || stop.received()) return ended;
    std::this_thread::sleep_for(kPoll);
  }
}

std::vector<EndedChild> ChildProcesses::terminate_all() {
  for (const Child& child : children_) kill(child.pid, SIGTERM);
  std::vector<EndedChild> ended;
  while (!children_.empty()) {
    std::vector<EndedChild> some = reap(true);
    ended.insert(ended.end(), some.begin(), some.end());
  }
  return ended;
}

}  // namespace keel
