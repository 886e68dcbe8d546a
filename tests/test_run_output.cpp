// What `keel run` leaves in its output folder when things go wrong and when they go right: a disk
// that fills up, output paths that turn bad during the run, SIGTERM and SIGINT, a killed batch, an
// output folder of another run; the self-describing output of a completed run (units, mass, h and
// step in the snapshots, run.json's discretisation and dt statistics, the last frame and series
// row at t_end exactly); fluid leaving the domain under outflow = "remove".
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <regex>
#include <thread>

#include "cli_helpers.hpp"

namespace {
using namespace keel::test;

// Starts `keel ARGS...` as a child process (stdout and stderr into DIR/stdout, DIR/stderr); a
// positive `file_size_limit` caps the size of every file it writes (RLIMIT_FSIZE), as a full disk
// would, with SIGXFSZ ignored so that writes fail instead of killing it.
pid_t start_keel(const std::vector<std::string>& args, const fs::path& dir, rlim_t file_size_limit = 0) {
  const std::string out = (dir / "stdout").string(), err = (dir / "stderr").string();
  const pid_t pid = fork();
  if (pid != 0) return pid;
  if (file_size_limit > 0) {
    const rlimit limit{file_size_limit, file_size_limit};
    setrlimit(RLIMIT_FSIZE, &limit);
    signal(SIGXFSZ, SIG_IGN);
  }
  if (!freopen(out.c_str(), "w", stdout) || !freopen(err.c_str(), "w", stderr)) _exit(127);
  std::vector<char*> argv = {const_cast<char*>(KEEL_BINARY)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(KEEL_BINARY, argv.data());
  _exit(127);
}

int exit_status_of(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Polls `ready` every 50 ms for up to `seconds`.
template <class Ready>
bool wait_until(Ready ready, double seconds = 60) {
  for (int k = 0; k < seconds * 20; ++k) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

// A top-level number of run.json (0 if absent).
double json_number(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": ([-0-9.e+]+)"))) return 0;
  return std::stod(m[1]);
}

std::vector<fs::path> temporary_files(const fs::path& dir) {
  std::vector<fs::path> tmp;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".tmp") tmp.push_back(e.path());
  return tmp;
}

double time_attribute(const fs::path& snapshot) {
  double t = -1;
  const hid_t file = H5Fopen(snapshot.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return t;
  const hid_t attr = H5Aopen(file, "time", H5P_DEFAULT);
  if (attr >= 0) H5Aread(attr, H5T_NATIVE_DOUBLE, &t), H5Aclose(attr);
  H5Fclose(file);
  return t;
}

std::string string_attribute(hid_t object, const char* name) {
  const hid_t attr = H5Aopen(object, name, H5P_DEFAULT);
  if (attr < 0) return "";
  const hid_t type = H5Aget_type(attr);
  std::string value(H5Tget_size(type), '\0');
  H5Aread(attr, type, value.data());
  H5Tclose(type);
  H5Aclose(attr);
  return value.c_str();
}

std::size_t count(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

// After an output failure: exit 4, one short message and no HDF5 error stack, run.json saying
// what happened, no temporary file, and an XDMF that lists only the snapshots on disk.
void expect_clean_output_failure(int status, const fs::path& dir, const fs::path& out, const std::string& culprit) {
  EXPECT_EQ(status, 4);
  const std::string err = slurp(dir / "stderr");
  EXPECT_NE(err.find("keel: output failure: "), std::string::npos) << err;
  EXPECT_NE(err.find(culprit), std::string::npos) << err;
  EXPECT_EQ(err.find("HDF5-DIAG"), std::string::npos) << err;
  EXPECT_LT(err.size(), 1000u) << err;
  const std::string run = slurp(out / "run.json");
  EXPECT_NE(run.find("\"status\": \"output_error\""), std::string::npos) << run;
  EXPECT_NE(run.find(culprit), std::string::npos) << run;
  EXPECT_EQ(temporary_files(out), std::vector<fs::path>{});
}

// A file-size cap below one snapshot: the first snapshot cannot be written.
TEST(RunOutput, SnapshotThatCannotBeWrittenStopsTheRunCleanly) {
  const fs::path dir = scratch("fsize"), out = dir / "out";
  const pid_t pid = start_keel({"run", "--out", out.string(), "--set", "case.t_end=0.01", "--threads", "1"}, dir, 200000);
  expect_clean_output_failure(exit_status_of(pid), dir, out, "snap_00000.h5");
  EXPECT_FALSE(fs::exists(out / "snapshots/snap_00000.h5"));
}

// A disk that fills up in the middle of the run: a 1.2 MB tmpfs holds two snapshots of the dam
// break (470 kB each), not three. Needs a private mount namespace (unshare -m, as root).
TEST(RunOutput, FullDiskKeepsTheLastGoodSnapshot) {
  const fs::path dir = scratch("disk_full"), kept = dir / "kept";
  const fs::path mnt = dir / "mnt", out = mnt / "out";
  fs::create_directories(mnt);
  const std::string inner = "mount -t tmpfs -o size=1200k tmpfs " + mnt.string() + " && { " + KEEL_BINARY + " run --out " +
                            out.string() + " --set case.t_end=0.05 --threads 1 --no-progress 2> " +
                            (dir / "stderr").string() + "; echo $? > " + (dir / "status").string() + "; cp -a " +
                            out.string() + " " + kept.string() + "; }";
  const Result r = shell("unshare -m sh -c '" + inner + "'", dir);
  if (r.status != 0 && !fs::exists(dir / "status")) GTEST_SKIP() << "no private tmpfs here (unshare -m): " << r.err;
  expect_clean_output_failure(std::stoi(slurp(dir / "status")), dir, kept, "snap_00002.h5");
  EXPECT_TRUE(hdf5_readable(kept / "snapshots/snap_00001.h5"));
  EXPECT_FALSE(fs::exists(kept / "snapshots/snap_00002.h5"));
  const std::string xdmf = slurp(kept / "snapshots.xdmf");
  EXPECT_NE(xdmf.find("snap_00001.h5"), std::string::npos) << xdmf;
  EXPECT_EQ(xdmf.find("snap_00002.h5"), std::string::npos) << xdmf;
}

// `snapshots` replaced by a file, and run.json by a folder, while the run goes on.
TEST(RunOutput, OutputPathsTurningBadDuringTheRun) {
  const fs::path dir = scratch("bad_paths"), out = dir / "out";
  pid_t pid = start_keel({"run", "--out", out.string(), "--threads", "1", "--no-progress"}, dir);
  ASSERT_TRUE(wait_until([&] { return fs::exists(out / "snapshots/snap_00001.h5"); }));
  fs::rename(out / "snapshots", dir / "moved_snapshots");
  std::ofstream(out / "snapshots") << "in the way";
  expect_clean_output_failure(exit_status_of(pid), dir, out, "snapshots");

  const fs::path out2 = dir / "out2";
  pid = start_keel({"run", "--out", out2.string(), "--threads", "1", "--no-progress"}, dir);
  ASSERT_TRUE(wait_until([&] { return fs::exists(out2 / "snapshots/snap_00001.h5"); }));
  fs::remove(out2 / "run.json");
  fs::create_directory(out2 / "run.json");
  EXPECT_EQ(exit_status_of(pid), 4);
  const std::string err = slurp(dir / "stderr");
  EXPECT_NE(err.find("keel: output failure: cannot write " + (out2 / "run.json").string()), std::string::npos) << err;
}

// SIGTERM: run.json has been updated while running; the run ends after its step with a final
// snapshot, "interrupted" and 128 + 15.
TEST(RunOutput, SigtermEndsTheRunInterruptedWithAFinalSnapshot) {
  const fs::path dir = scratch("sigterm"), out = dir / "out";
  const pid_t pid = start_keel({"run", "--out", out.string(), "--threads", "1", "--no-progress"}, dir);
  ASSERT_TRUE(wait_until([&] { return json_number(slurp(out / "run.json"), "steps") > 0; }))
      << "run.json not updated while running";
  const std::string running = slurp(out / "run.json");
  EXPECT_NE(running.find("\"status\": \"running\""), std::string::npos) << running;
  EXPECT_GT(json_number(running, "t_simulated"), 0) << running;
  kill(pid, SIGTERM);
  EXPECT_EQ(exit_status_of(pid), 128 + SIGTERM);
  const std::string run = slurp(out / "run.json");
  EXPECT_NE(run.find("\"status\": \"interrupted\""), std::string::npos) << run;
  EXPECT_NE(run.find("SIGTERM"), std::string::npos) << run;
  const double t = json_number(run, "t_simulated");
  EXPECT_GT(json_number(run, "steps"), json_number(running, "steps"));
  const std::string xdmf = slurp(out / "snapshots.xdmf");
  const std::size_t frames = count(xdmf, "<Time ");
  char name[32];
  std::snprintf(name, sizeof name, "snapshots/snap_%05zu.h5", frames - 1);
  EXPECT_NEAR(time_attribute(out / name), t, 1e-9 * t) << "the last snapshot is of the last step (run.json: 10 digits)";
  EXPECT_NE(slurp(dir / "stderr").find("keel: interrupted"), std::string::npos);
}

TEST(RunOutput, SigintEndsTheRunWith130) {
  const fs::path dir = scratch("sigint"), out = dir / "out";
  const pid_t pid = start_keel({"run", "--out", out.string(), "--threads", "1", "--no-progress"}, dir);
  ASSERT_TRUE(wait_until([&] { return fs::exists(out / "snapshots/snap_00001.h5"); }));
  kill(pid, SIGINT);
  EXPECT_EQ(exit_status_of(pid), 128 + SIGINT);
  EXPECT_NE(slurp(out / "run.json").find("\"status\": \"interrupted\""), std::string::npos);
}

// A batch killed with SIGKILL: its run gets SIGTERM and ends interrupted, not orphaned; while it
// ran, the summary said so.
TEST(RunOutput, KilledBatchTakesItsRunWithIt) {
  const fs::path dir = scratch("batch_killed"), out = dir / "out";
  const fs::path sweep = dir / "sweep.toml";
  std::ofstream(sweep) << "scene = \"" << KEEL_SOURCE_DIR << "/cases/dam_break.toml\"\nout = \"" << out.string()
                       << "\"\n[[runs]]\nname = \"long\"\nset = [\"case.t_end=5\"]\n";
  const pid_t batch = start_keel({"batch", sweep.string()}, dir);
  const fs::path run_dir = out / "00000_long";
  const bool started = wait_until([&] { return json_number(slurp(run_dir / "run.json"), "pid") > 0; });
  if (!started) kill(batch, SIGKILL);
  ASSERT_TRUE(started);
  EXPECT_NE(slurp(out / "summary.csv").find(",running,"), std::string::npos) << slurp(out / "summary.csv");
  const auto child = static_cast<pid_t>(json_number(slurp(run_dir / "run.json"), "pid"));
  kill(batch, SIGKILL);
  exit_status_of(batch);
  const auto gone = [&] {
    const std::string stat = slurp("/proc/" + std::to_string(child) + "/stat");
    return stat.empty() || stat.find(") Z ") != std::string::npos;  // ended (a zombie waits for init)
  };
  EXPECT_TRUE(wait_until(gone, 30)) << "the run of a killed batch goes on";
  EXPECT_TRUE(wait_until([&] { return slurp(run_dir / "run.json").find("\"interrupted\"") != std::string::npos; }, 10))
      << slurp(run_dir / "run.json");
  if (!gone()) kill(child, SIGKILL);
}

// A batch stopped by SIGTERM: its run ends interrupted, and the summary row gives the steps and
// the time it reached.
TEST(RunOutput, InterruptedBatchRowShowsHowFarTheRunCame) {
  const fs::path dir = scratch("batch_sigterm"), out = dir / "out";
  const fs::path sweep = dir / "sweep.toml";
  std::ofstream(sweep) << "scene = \"" << KEEL_SOURCE_DIR << "/cases/dam_break.toml\"\nout = \"" << out.string()
                       << "\"\n[[runs]]\nname = \"long\"\nset = [\"case.t_end=5\"]\n";
  const pid_t batch = start_keel({"batch", sweep.string()}, dir);
  const bool stepping = wait_until([&] { return json_number(slurp(out / "00000_long/run.json"), "steps") > 0; });
  kill(batch, SIGTERM);
  ASSERT_TRUE(stepping);
  EXPECT_EQ(exit_status_of(batch), 128 + SIGTERM);
  const std::string summary = slurp(out / "summary.csv");
  std::smatch row;
  ASSERT_TRUE(std::regex_search(summary, row, std::regex(",interrupted,143,([0-9]+),([0-9.e+-]+),"))) << summary;
  EXPECT_GT(std::stol(row[1]), 0) << summary;
  EXPECT_GT(std::stod(row[2]), 0) << summary;
}

// A folder that holds another run's output is refused; --overwrite clears it (stale snapshots
// included) and keeps files that are not keel's.
TEST(RunOutput, OutputFolderOfAnotherRun) {
  const fs::path dir = scratch("overwrite"), out = dir / "out";
  const std::string run = "run --out " + out.string() + " --set case.t_end=0.001 --threads 1";
  ASSERT_EQ(run_keel(run, dir).status, 0);
  std::ofstream(out / "snapshots/snap_00042.h5") << "stale";
  std::ofstream(out / "notes.txt") << "mine";
  const Result again = run_keel(run, dir);
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("--overwrite"), std::string::npos) << again.err;
  ASSERT_EQ(run_keel(run + " --overwrite", dir).status, 0);
  EXPECT_FALSE(fs::exists(out / "snapshots/snap_00042.h5"));
  EXPECT_TRUE(fs::exists(out / "notes.txt"));
  EXPECT_TRUE(fs::exists(out / "snapshots/snap_00001.h5"));
}

// t_end a multiple of the snapshot interval: each frame once, the last at t_end exactly; a series
// interval beyond t_end still gives a last row at t_end.
TEST(RunOutput, LastFrameAndRowAtTheEndTimeOnce) {
  const fs::path dir = scratch("last_frame"), out = dir / "out";
  const Result r = run_keel("run --out " + out.string() + " --set case.t_end=0.02 --set output.series_interval=1 --threads 1", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string xdmf = slurp(out / "snapshots.xdmf");
  EXPECT_EQ(count(xdmf, "<Time "), 3u) << xdmf;
  EXPECT_FALSE(fs::exists(out / "snapshots/snap_00003.h5"));
  EXPECT_EQ(time_attribute(out / "snapshots/snap_00002.h5"), 0.02);
  EXPECT_EQ(json_number(slurp(out / "run.json"), "t_simulated"), 0.02);
  std::ifstream series(out / "series.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(series, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u) << "header, t = 0 and t = t_end";
  EXPECT_EQ(lines[2].substr(0, 5), "0.02,");
}

// Units of every column and dataset, the snapshot's mass, h and step, run.json's discretisation,
// dt statistics and timestamps.
TEST(RunOutput, OutputDescribesItself) {
  const fs::path dir = scratch("self_describing"), out = dir / "out";
  ASSERT_EQ(run_keel("run --out " + out.string() + " --set case.t_end=0.002 --threads 1", dir).status, 0);
  const std::string units = slurp(out / "series.units.csv");
  std::ifstream series(out / "series.csv");
  std::string header;
  std::getline(series, header);
  EXPECT_EQ(units, header + "\ns,s,J/m,J/m,J/m,kg/m,m\n");

  const hid_t file = H5Fopen((out / "snapshots/snap_00001.h5").string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const auto& [name, unit] : std::vector<std::pair<const char*, const char*>>{
           {"x", "m"}, {"z", "m"}, {"xyz", "m"}, {"m", "kg/m"}, {"vx", "m/s"}, {"rho", "kg/m^3"}, {"p", "Pa"}, {"id", "1"}}) {
    const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
    ASSERT_GE(set, 0) << name;
    EXPECT_EQ(string_attribute(set, "units"), unit) << name;
    H5Dclose(set);
  }
  long step = 0;
  double h = 0;
  const hid_t step_attr = H5Aopen(file, "step", H5P_DEFAULT), h_attr = H5Aopen(file, "h", H5P_DEFAULT);
  ASSERT_GE(step_attr, 0);
  ASSERT_GE(h_attr, 0);
  H5Aread(step_attr, H5T_NATIVE_LONG, &step);
  H5Aread(h_attr, H5T_NATIVE_DOUBLE, &h);
  H5Aclose(step_attr);
  H5Aclose(h_attr);
  H5Fclose(file);

  const std::string run = slurp(out / "run.json");
  EXPECT_EQ(step, json_number(run, "steps"));
  EXPECT_DOUBLE_EQ(h, 1.5 * 0.00142875);
  EXPECT_DOUBLE_EQ(json_number(run, "dx"), 0.00142875);
  EXPECT_DOUBLE_EQ(json_number(run, "h"), h);
  EXPECT_DOUBLE_EQ(json_number(run, "c0"), 20);
  std::smatch dt;
  ASSERT_TRUE(std::regex_search(run, dt, std::regex("\"dt\": \\{\"min\": ([0-9.e+-]+), \"median\": ([0-9.e+-]+), \"max\": ([0-9.e+-]+)\\}")))
      << run;
  EXPECT_GT(std::stod(dt[1]), 0);
  EXPECT_LE(std::stod(dt[1]), std::stod(dt[2]));
  EXPECT_LE(std::stod(dt[2]), std::stod(dt[3]));
  const std::regex iso("\"(started|ended)\": \"\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\dZ\"");
  EXPECT_EQ(std::distance(std::sregex_iterator(run.begin(), run.end(), iso), std::sregex_iterator()), 2) << run;
}

// Walls lowered to 6 cm: the column spills over the left wall and out of the domain at once.
// Under outflow = "remove" (the dam break's choice) the run completes, counts what it removed
// (run.json, log.txt) and the later snapshots hold fewer particles.
TEST(Outflow, FluidLeavingTheDomainIsRemovedAndCounted) {
  const fs::path dir = scratch("outflow"), out = dir / "out";
  const Result r = run_keel("run --out " + out.string() + " --set case.t_end=0.2 --set particles.dx=0.0057 " +
                                "--set 'walls.0.max=[0.4,0.06]' --threads 1",
                            dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string run = slurp(out / "run.json");
  EXPECT_NE(run.find("\"status\": \"completed\""), std::string::npos) << run;
  const double removed = json_number(run, "outflow_removed"), first = json_number(run, "outflow_first_time");
  EXPECT_GT(removed, 0) << run;
  EXPECT_GT(first, 0) << run;
  EXPECT_LT(first, 0.2) << run;
  EXPECT_NE(slurp(out / "log.txt").find("were removed, the first at t = "), std::string::npos);
  const std::string xdmf = slurp(out / "snapshots.xdmf");
  const std::size_t total = static_cast<std::size_t>(json_number(run, "total"));
  const std::string last = "NumberOfElements=\"" + std::to_string(total - static_cast<std::size_t>(removed)) + "\"";
  EXPECT_NE(xdmf.rfind(last), std::string::npos) << "the last frame holds the particles that are left";
  EXPECT_TRUE(hdf5_readable(out / "snapshots/snap_00002.h5"));
}

// The default scene (a coarser dam break) runs on to 2 s, long after the run-up reaches the far wall.
TEST(Outflow, DamBreakRunsToTwoSeconds) {
  const fs::path dir = scratch("dam_break_long"), out = dir / "out";
  const Result r = run_keel("run " + std::string(KEEL_SOURCE_DIR) + "/cases/dam_break.toml --out " + out.string() +
                                " --set case.t_end=2 --set particles.dx=0.0057 --set output.snapshot_interval=0.5 --threads 1",
                            dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json_number(slurp(out / "run.json"), "t_simulated"), 2);
}

}  // namespace
