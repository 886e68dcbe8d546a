// keel batch: the sweep loader's runs (order, names, folders, defaults) in process; then the
// executable on a 2x2 grid of the hydrostatic tank (each run a hundredth of a second, a few
// milliseconds of wall time): folders and summary, resume, reruns when a run's overrides change,
// failed runs, bad sweep files (exit 2), and the same sweep shared by two MPI ranks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "scene/sweep_loader.hpp"

namespace {
namespace fs = std::filesystem;
using namespace keel::test;

const std::string kScene = std::string(KEEL_SOURCE_DIR) + "/cases/hydrostatic.toml";

fs::path write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

// 2 resolutions x 2 wall treatments, each run 0.01 s of the tank (10 to 20 steps).
std::string grid_sweep(const fs::path& out, const std::string& t_end = "0.01") {
  return "scene = \"" + kScene + "\"\nout = \"" + out.string() + "\"\njobs = 2\n\n[grid]\n" +
         "particles.dx = [0.05, 0.1]\nphysics.boundary = [\"dynamic\", \"adami\"]\n\n" +
         "[[runs]]\nname = \"short\"\nset = [\"case.t_end=" + t_end + "\"]\n";
}

const std::vector<std::string> kGridFolders = {"00000_short_dx=0.05_boundary=dynamic", "00001_short_dx=0.05_boundary=adami",
                                               "00002_short_dx=0.1_boundary=dynamic", "00003_short_dx=0.1_boundary=adami"};

using Row = std::map<std::string, std::string>;  // column → cell

std::vector<std::string> cells(const std::string& line) {  // the test's cells hold no commas
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

std::vector<Row> summary(const fs::path& out) {
  std::ifstream in(out / "summary.csv");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = cells(line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> c = cells(line);
    EXPECT_EQ(c.size(), header.size()) << line;
    Row row;
    for (std::size_t k = 0; k < header.size() && k < c.size(); ++k) row[header[k]] = c[k];
    rows.push_back(row);
  }
  return rows;
}

std::vector<std::string> column(const std::vector<Row>& rows, const std::string& name) {
  std::vector<std::string> values;
  for (const Row& r : rows) values.push_back(r.at(name));
  return values;
}

std::vector<std::string> repeated(const std::string& value, std::size_t n) { return std::vector<std::string>(n, value); }

TEST(SweepLoader, RunsAreTheListTimesTheGridInFileOrder) {
  const fs::path dir = scratch("sweep_loader");
  write(dir / "scene.toml", "");  // the loader only needs it to exist
  const fs::path file = write(dir / "study.toml",
                              "scene = \"scene.toml\"\n[grid]\nphysics.boundary = [\"dynamic\", \"adami\"]\n"
                              "particles.dx = [0.05, 0.1, 1e-3]\n[[runs]]\nname = \"a\"\n"
                              "[[runs]]\nname = \"b b\"\nset = [\"case.t_end = 0.5\", \"case.title=\\\"x/y\\\"\"]\n");
  const keel::Sweep s = keel::load_sweep_file(file.string());
  EXPECT_EQ(s.scene, (dir / "scene.toml").string());
  EXPECT_EQ(s.out, "out/study");
  EXPECT_EQ(s.jobs, 0);
  EXPECT_EQ(s.threads, 1);
  EXPECT_EQ(s.keys, (std::vector<std::string>{"physics.boundary", "particles.dx", "case.t_end", "case.title"}));
  ASSERT_EQ(s.runs.size(), 12u);
  EXPECT_EQ(s.runs[0].folder, "00000_a_boundary=dynamic_dx=0.05");
  EXPECT_EQ(s.runs[2].name, "a_boundary=dynamic_dx=0.001");
  EXPECT_EQ(s.runs[3].name, "a_boundary=adami_dx=0.05");
  EXPECT_EQ(s.runs[11].folder, "00011_b_b_boundary=adami_dx=0.001");
  EXPECT_EQ(s.runs[11].sets,
            (std::vector<std::string>{"case.t_end=0.5", "case.title=\"x/y\"", "physics.boundary='adami'", "particles.dx=0.001"}));
  EXPECT_EQ(s.runs[11].values.at("case.title"), "x/y");
  EXPECT_EQ(s.runs[0].values.count("case.title"), 0u);
}

TEST(Batch, GridRunsEveryPointIntoItsOwnFolder) {
  const fs::path dir = scratch("batch_grid"), out = dir / "out";
  const Result r = run_keel("batch " + write(dir / "sweep.toml", grid_sweep(out)).string(), dir);
  ASSERT_EQ(r.status, 0) << r.err << slurp(dir / "stdout");
  std::ifstream csv(out / "summary.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "name,folder,particles.dx,physics.boundary,case.t_end,status,exit_status,steps,t_simulated,"
                    "wall_seconds,particle_steps_per_second,rank");
  const std::vector<Row> rows = summary(out);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(column(rows, "folder"), kGridFolders);
  EXPECT_EQ(column(rows, "status"), repeated("completed", 4));
  EXPECT_EQ(column(rows, "exit_status"), repeated("0", 4));
  EXPECT_EQ(column(rows, "particles.dx"), (std::vector<std::string>{"0.05", "0.05", "0.1", "0.1"}));
  EXPECT_EQ(column(rows, "physics.boundary"), (std::vector<std::string>{"dynamic", "adami", "dynamic", "adami"}));
  for (const Row& row : rows) {
    EXPECT_GT(std::stol(row.at("steps")), 0);
    EXPECT_GE(std::stod(row.at("t_simulated")), 0.01);
    const fs::path run = out / row.at("folder");
    EXPECT_NE(slurp(run / "run.json").find("\"status\": \"completed\""), std::string::npos) << run;
    EXPECT_NE(slurp(run / "stdout.txt").find("keel: completed"), std::string::npos) << run;
    EXPECT_TRUE(fs::exists(run / "stderr.txt"));
  }
}

TEST(Batch, ResumeSkipsCompletedRunsAndRerunsTheOthers) {
  const fs::path dir = scratch("batch_resume"), out = dir / "out";
  const std::string sweep = write(dir / "sweep.toml", grid_sweep(out)).string();
  ASSERT_EQ(run_keel("batch " + sweep, dir).status, 0);
  ASSERT_EQ(run_keel("batch " + sweep, dir).status, 0);
  EXPECT_EQ(column(summary(out), "status"), repeated("skipped-completed", 4));

  fs::remove(out / kGridFolders[2] / "run.json");
  ASSERT_EQ(run_keel("batch " + sweep, dir).status, 0);
  EXPECT_EQ(column(summary(out), "status"),
            (std::vector<std::string>{"skipped-completed", "skipped-completed", "completed", "skipped-completed"}));

  // the same folders with other overrides are other runs: all of them run again
  write(dir / "sweep.toml", grid_sweep(out, "0.012"));
  ASSERT_EQ(run_keel("batch " + sweep, dir).status, 0);
  EXPECT_EQ(column(summary(out), "status"), repeated("completed", 4));
}

TEST(Batch, FailedRunsAreInTheSummaryAndTheExitStatus) {
  const fs::path dir = scratch("batch_failed"), out = dir / "out";
  const std::string runs = "scene = \"" + kScene + "\"\nout = \"" + out.string() + "\"\n" +
                           "[[runs]]\nname = \"ok\"\nset = [\"particles.dx=0.1\", \"case.t_end=0.01\"]\n" +
                           "[[runs]]\nname = \"blowup\"\nset = [\"particles.dx=0.1\", \"time.dt=0.02\", \"case.t_end=0.2\"]\n" +
                           "[[runs]]\nname = \"into_the_wall\"\nset = [\"fluid_regions.0.min.0=-0.02\"]\n";
  const Result r = run_keel("batch " + write(dir / "sweep.toml", runs).string(), dir);
  EXPECT_EQ(r.status, 3) << r.err;
  const std::vector<Row> rows = summary(out);
  EXPECT_EQ(column(rows, "status"), (std::vector<std::string>{"completed", "numerical_failure", "error"}));
  EXPECT_EQ(column(rows, "exit_status"), (std::vector<std::string>{"0", "3", "2"}));
  EXPECT_NE(slurp(out / "00002_into_the_wall" / "stderr.txt").find("fluid_regions[0]"), std::string::npos);
}

void expect_bad_sweep(const std::string& name, const std::string& text, std::initializer_list<const char*> words) {
  const fs::path dir = scratch("batch_bad_" + name);
  const fs::path sweep = write(dir / "sweep.toml", text);
  const Result r = run_keel("batch " + sweep.string(), dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(sweep.string()), std::string::npos) << r.err;
  for (const char* w : words) EXPECT_NE(r.err.find(w), std::string::npos) << "missing '" << w << "' in: " << r.err;
}

const std::string kGrid = "[grid]\n\"case.t_end\" = [0.01]\n";

TEST(Batch, UnknownSweepKey) {
  expect_bad_sweep("key", "scene = \"" + kScene + "\"\njobz = 2\n" + kGrid, {"jobz", "unknown key", "jobs"});
}
TEST(Batch, MissingSceneFile) {
  expect_bad_sweep("scene", "scene = \"nope.toml\"\n" + kGrid, {"scene", "nope.toml", "relative to the sweep file"});
}
TEST(Batch, WrongSweepType) {
  expect_bad_sweep("type", "scene = \"" + kScene + "\"\njobs = \"two\"\n" + kGrid, {"jobs", "positive integer", "string"});
}
TEST(Batch, GridValueNotAnArray) {
  expect_bad_sweep("array", "scene = \"" + kScene + "\"\n[grid]\nparticles.dx = 0.1\n",
                   {"grid.particles.dx", "non-empty array"});
}
TEST(Batch, UnknownSceneKeyInGrid) {
  expect_bad_sweep("scene_key", "scene = \"" + kScene + "\"\n[grid]\nparticles.dxx = [0.1]\n",
                   {"particles.dxx", "unknown key", "hydrostatic.toml"});
}

#ifdef KEEL_MPIEXEC
// OpenMPI's mpirun: as root it needs --allow-run-as-root; --oversubscribe lets 2 ranks share 1 core.
TEST(Batch, MpiRanksShareTheRuns) {
  const fs::path dir = scratch("batch_mpi"), out = dir / "out";
  const std::string sweep = write(dir / "sweep.toml", grid_sweep(out)).string();
  const Result r = shell(std::string(KEEL_MPIEXEC) + " --allow-run-as-root --oversubscribe -n 2 " + KEEL_BINARY +
                             " batch " + sweep, dir);
  ASSERT_EQ(r.status, 0) << r.err << slurp(dir / "stdout");
  const std::vector<Row> rows = summary(out);
  EXPECT_EQ(column(rows, "folder"), kGridFolders);
  EXPECT_EQ(column(rows, "status"), repeated("completed", 4));
  EXPECT_EQ(column(rows, "rank"), (std::vector<std::string>{"0", "1", "0", "1"}));  // run i on rank i % 2
  EXPECT_FALSE(fs::exists(out / "summary_rank0.csv"));
  EXPECT_FALSE(fs::exists(out / "summary_rank1.csv"));
}
#endif

}  // namespace
