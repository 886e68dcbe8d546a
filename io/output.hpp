// Run output under --out DIR: run.json (written at start, updated at the end, always atomically),
// series.csv (flushed each row), HDF5 snapshots with an XDMF index ParaView reads as a time
// series, and log.txt. Everything on disk stays readable if the run dies at any point.
#pragma once
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "sph/particles.hpp"

namespace keel {

// The output folder cannot be created or written: bad input (exit 2).
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunInfo {
  std::string status;   // "running", "completed", "numerical_failure", "error"
  std::string message;
  std::size_t n_fluid = 0, n_wall = 0, n_body = 0;
  long steps = 0;
  double t_simulated = 0, t_end = 0, wall_seconds = 0, particle_steps_per_second = 0;
  double body_seconds = 0;  // of wall_seconds, spent in the body coupling and Bullet
  int threads = 1;
  std::vector<std::string> effects;
  std::vector<std::pair<std::string, double>> dt_limits;  // time-step limit → share of the steps it set
  std::string version, scene_path, command;
  std::string preflight;  // the pre-flight estimate as a JSON object (scene/preflight.hpp), or empty
};

// Creates DIR (and parents) and checks that it is writable.
void prepare_output_dir(const std::string& dir);
void write_run_json(const std::string& dir, const RunInfo& info);
// Reads back the run.json in DIR: status, message, steps, times, rate and command (what a batch
// summary needs). No run.json gives an empty status.
RunInfo read_run_json(const std::string& dir);

class SeriesWriter {
 public:
  SeriesWriter(const std::string& path, const std::vector<std::string>& columns);
  void row(const std::vector<double>& values);

 private:
  std::ofstream out_;
};

class SnapshotWriter {
 public:
  // writes DIR/snapshots/ and DIR/snapshots.xdmf; `fields`: names of particle fields, each one
  // the particles have (checked by the caller)
  SnapshotWriter(const std::string& dir, std::vector<std::string> fields);
  void write(double t, const Particles& p);
  int count() const { return static_cast<int>(times_.size()); }

 private:
  void write_xdmf() const;
  std::string dir_;
  std::vector<std::string> fields_;
  std::vector<FieldInfo::Type> types_;
  std::vector<double> times_;
  std::vector<std::size_t> sizes_;
};

// Writes `text` to `path` through a temporary file and a rename, so readers never see half a file.
void write_atomically(const std::string& path, const std::string& text);

}  // namespace keel
