// Output writers; see output.hpp.
#include "io/output.hpp"

#include <hdf5.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iterator>
#include <optional>
#include <sstream>

namespace keel {
namespace fs = std::filesystem;
namespace {

std::string json_string(const std::string& s) {
  std::ostringstream o;
  o << '"';
  for (char c : s) {
    if (c == '"' || c == '\\') o << '\\' << c;
    else if (c == '\n') o << "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) o << ' ';
    else o << c;
  }
  o << '"';
  return o.str();
}

// A top-level "key": value as write_run_json writes it: a string unescaped, a number as text.
std::optional<std::string> json_field(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const std::size_t at = json.find(tag);
  if (at == std::string::npos) return std::nullopt;
  std::size_t k = at + tag.size();
  if (json[k] != '"') return json.substr(k, json.find_first_of(",\n}", k) - k);
  std::string value;
  for (++k; k < json.size() && json[k] != '"'; ++k) {
    if (json[k] == '\\' && k + 1 < json.size()) {
      ++k;
      value += json[k] == 'n' ? '\n' : json[k];
    } else {
      value += json[k];
    }
  }
  return value;
}

double json_number(const std::string& json, const std::string& key) {
  const std::optional<std::string> text = json_field(json, key);
  return text ? std::strtod(text->c_str(), nullptr) : 0.0;
}

std::string snapshot_name(int k) {
  std::ostringstream s;
  s << "snapshots/snap_" << std::setw(5) << std::setfill('0') << k << ".h5";
  return s.str();
}

hid_t hdf5_type(const std::vector<double>&) { return H5T_NATIVE_DOUBLE; }
hid_t hdf5_type(const std::vector<std::uint8_t>&) { return H5T_NATIVE_UINT8; }
hid_t hdf5_type(const std::vector<std::int64_t>&) { return H5T_NATIVE_INT64; }

// XDMF's number type and precision of a field
std::pair<const char*, int> xdmf_type(FieldInfo::Type t) {
  if (t == FieldInfo::Type::u8) return {"UChar", 1};
  if (t == FieldInfo::Type::i64) return {"Int", 8};
  return {"Float", 8};
}

template <class T>
void dataset(hid_t file, const char* name, hid_t type, const std::vector<T>& v) {
  const hsize_t n = v.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t set = H5Dcreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (n > 0) H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(set);
  H5Sclose(space);
}

}  // namespace

void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream o(tmp, std::ios::trunc);
    o << text;
    if (!o) throw OutputError("cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

void prepare_output_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw OutputError("output folder " + dir + ": cannot create it (" + ec.message() + ")");
  const std::string probe = (fs::path(dir) / ".keel_write_test").string();
  std::ofstream o(probe);
  if (!o) throw OutputError("output folder " + dir + ": not writable");
  o.close();
  fs::remove(probe, ec);
}

void write_run_json(const std::string& dir, const RunInfo& r) {
  std::ostringstream j;
  j << std::setprecision(10);
  j << "{\n  \"status\": " << json_string(r.status) << ",\n  \"message\": " << json_string(r.message)
    << ",\n  \"particles\": {\"fluid\": " << r.n_fluid << ", \"wall\": " << r.n_wall << ", \"body\": " << r.n_body
    << ", \"total\": " << (r.n_fluid + r.n_wall + r.n_body) << "},\n  \"steps\": " << r.steps
    << ",\n  \"t_simulated\": " << r.t_simulated << ",\n  \"t_end\": " << r.t_end
    << ",\n  \"wall_seconds\": " << r.wall_seconds << ",\n  \"body_seconds\": " << r.body_seconds
    << ",\n  \"particle_steps_per_second\": "
    << r.particle_steps_per_second << ",\n  \"dt_limits\": {";
  for (std::size_t k = 0; k < r.dt_limits.size(); ++k)
    j << (k ? ", " : "") << json_string(r.dt_limits[k].first) << ": " << r.dt_limits[k].second;
  j << "},\n  \"threads\": " << r.threads << ",\n  \"effects\": [";
  for (std::size_t k = 0; k < r.effects.size(); ++k) j << (k ? ", " : "") << json_string(r.effects[k]);
  j << "],\n  \"version\": " << json_string(r.version) << ",\n  \"scene\": " << json_string(r.scene_path)
    << ",\n  \"command\": " << json_string(r.command);
  if (!r.preflight.empty()) j << ",\n  \"preflight\": " << r.preflight;
  j << "\n}\n";
  write_atomically((fs::path(dir) / "run.json").string(), j.str());
}

RunInfo read_run_json(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "run.json");
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  RunInfo r;
  r.status = json_field(json, "status").value_or("");
  r.message = json_field(json, "message").value_or("");
  r.command = json_field(json, "command").value_or("");
  r.steps = static_cast<long>(json_number(json, "steps"));
  r.t_simulated = json_number(json, "t_simulated");
  r.t_end = json_number(json, "t_end");
  r.wall_seconds = json_number(json, "wall_seconds");
  r.particle_steps_per_second = json_number(json, "particle_steps_per_second");
  return r;
}

SeriesWriter::SeriesWriter(const std::string& path, const std::vector<std::string>& columns) : out_(path) {
  if (!out_) throw OutputError("cannot write " + path);
  for (std::size_t k = 0; k < columns.size(); ++k) out_ << (k ? "," : "") << columns[k];
  out_ << '\n' << std::setprecision(10);
  out_.flush();
}

void SeriesWriter::row(const std::vector<double>& values) {
  for (std::size_t k = 0; k < values.size(); ++k) out_ << (k ? "," : "") << values[k];
  out_ << '\n';
  out_.flush();  // a killed run keeps every row written so far
}

SnapshotWriter::SnapshotWriter(const std::string& dir, std::vector<std::string> fields)
    : dir_(dir), fields_(std::move(fields)) {
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "snapshots", ec);
  if (ec) throw OutputError("cannot create " + dir + "/snapshots: " + ec.message());
}

void SnapshotWriter::write(double t, const Particles& p) {
  const std::string name = snapshot_name(count());
  const std::string path = (fs::path(dir_) / name).string(), tmp = path + ".tmp";
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) throw OutputError("cannot write " + tmp);
  std::vector<double> xyz(3 * p.size());
  for (std::size_t i = 0; i < p.size(); ++i) xyz[3 * i] = p.x[i], xyz[3 * i + 1] = 0.0, xyz[3 * i + 2] = p.z[i];
  dataset(file, "x", H5T_NATIVE_DOUBLE, p.x);
  dataset(file, "z", H5T_NATIVE_DOUBLE, p.z);
  dataset(file, "xyz", H5T_NATIVE_DOUBLE, xyz);
  types_.clear();
  for (const std::string& name : fields_)
    p.for_each_field(0, [&](const FieldInfo& info, const auto& v) {
      if (info.name != name) return;
      dataset(file, name.c_str(), hdf5_type(v), v);
      types_.push_back(info.type);
    });
  const hid_t scalar = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(file, "time", H5T_NATIVE_DOUBLE, scalar, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, H5T_NATIVE_DOUBLE, &t);
  H5Aclose(attr);
  H5Sclose(scalar);
  H5Fclose(file);
  fs::rename(tmp, path);
  times_.push_back(t);
  sizes_.push_back(p.size());
  write_xdmf();
}

void SnapshotWriter::write_xdmf() const {
  std::ostringstream x;
  x << std::setprecision(10);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
    << "<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < times_.size(); ++k) {
    const std::string f = snapshot_name(static_cast<int>(k));
    const std::size_t n = sizes_[k];
    x << "<Grid Name=\"t" << k << "\" GridType=\"Uniform\">\n<Time Value=\"" << times_[k] << "\"/>\n"
      << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
      << "<Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\"" << n << " 3\" NumberType=\"Float\" "
      << "Precision=\"8\" Format=\"HDF\">" << f << ":/xyz</DataItem></Geometry>\n";
    const auto attribute = [&](const char* name, const char* type, int prec) {
      x << "<Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Node\"><DataItem Dimensions=\""
        << n << "\" NumberType=\"" << type << "\" Precision=\"" << prec << "\" Format=\"HDF\">" << f << ":/"
        << name << "</DataItem></Attribute>\n";
    };
    for (std::size_t a = 0; a < fields_.size(); ++a) {
      const auto [type, precision] = xdmf_type(types_[a]);
      attribute(fields_[a].c_str(), type, precision);
    }
    x << "</Grid>\n";
  }
  x << "</Grid>\n</Domain>\n</Xdmf>\n";
  write_atomically((fs::path(dir_) / "snapshots.xdmf").string(), x.str());
}

}  // namespace keel
