// Scene loader: TOML text → validated keel::Scene (schema in docs/scene.md).
// Each read_* function below is the schema of one table, read through a strict Section
// (scene/toml_section.hpp): a typo is reported as an unknown key, never replaced by a default.
#include "scene/scene_loader.hpp"

#include "scene/toml_section.hpp"
#include "scene/effects.hpp"
#include "sph/effects/registry.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <tuple>
#include <utility>

namespace keel {
namespace {

using namespace toml_schema;

constexpr Range kHOverDx{"a number in [1, 3]", [](double v) { return v >= 1 && v <= 3; }};
constexpr Range kCfl{"a number in (0, 1]", [](double v) { return v > 0 && v <= 1; }};
constexpr Range kSigma{"the integer 1 or 2", [](double v) { return v == 1 || v == 2; }};

// The effect of `family` that `key` names in `s` (rows: sph/effects/registry.cpp and
// coupling/), with its parameters, which sit beside the name in the same table when the family
// has them: the allowed keys, ranges and defaults are the row's.
EffectChoice read_effect(const Section& s, std::string_view key, const std::string& family,
                         std::optional<std::string> fallback = std::nullopt, bool with_params = false) {
  EffectChoice choice{s.choose(key, known_names(all_effects(), family), std::move(fallback)), {}};
  if (!with_params) return choice;
  const EffectInfo& row = *find_effect(all_effects(), family, choice.name);
  std::vector<std::string> allowed = {std::string(key)};
  for (const ParamSpec& p : row.params) allowed.push_back(p.name);
  s.allow(allowed);
  for (const ParamSpec& p : row.params) {
    std::optional<double> value;
    if (p.type == ParamSpec::Type::flag) {
      if (s.has(p.name)) value = s.flag(p.name, false) ? 1.0 : 0.0;
    } else {
      value = s.optional_number(p.name, kAnyNumber, p.unit);
      if (value && !p.admits(*value)) s.fail(p.name, "expected " + p.range_text() + unit_suffix(p.unit));
    }
    if (!value && p.required) s.fail(p.name, "required key is missing; expected " + p.range_text() + unit_suffix(p.unit));
    if (!value) value = p.fallback;
    if (value) choice.params[p.name] = *value;
  }
  if (row.check)
    if (const auto [bad_key, problem] = row.check(choice); !problem.empty()) s.fail(bad_key, problem);
  return choice;
}

// ---- the schema, one table at a time; fallbacks are the defaults of keel::Scene ----

void read_case(const Section& s, Scene& scene) {
  s.allow({"title", "t_end"});
  scene.title = s.text("title", "");
  scene.t_end = s.number("t_end", kPositive, "s");
}

void read_particles(const Section& s, Scene& scene) {
  s.allow({"dx", "h_over_dx", "kernel"});
  scene.dx = s.number("dx", kPositive, "m");
  scene.h_over_dx = s.number("h_over_dx", kHOverDx, "", scene.h_over_dx);
  scene.kernel = read_effect(s, "kernel", "kernel", scene.kernel.name);
}

// [fluid] and each [[materials]] table: a name and the Tait equation of state (seed Eq. 13).
MaterialSpec read_material(const Section& s, std::string fallback_name) {
  s.allow({"name", "rho0", "c0", "gamma", "background_pressure"});
  MaterialSpec m;
  m.name = s.text("name", std::move(fallback_name));
  if (m.name.empty()) s.fail("name", "expected a non-empty string");
  m.rho0 = s.number("rho0", kPositive, "kg/m^3", m.rho0);
  m.c0 = s.number("c0", kPositive, "m/s");
  m.gamma = s.number("gamma", kAboveOne, "", m.gamma);
  m.background_pressure = s.number("background_pressure", kNonNegative, "Pa", m.background_pressure);
  return m;
}

void read_materials(const Section& root, Scene& scene) {
  scene.material() = read_material(root.section("fluid"), scene.material().name);
  for (const Section& s : root.sections("materials", 0)) {
    MaterialSpec m = read_material(s, "");
    for (const MaterialSpec& other : scene.materials)
      if (other.name == m.name) s.fail("name", "expected a unique material name; \"" + m.name + "\" is taken");
    scene.materials.push_back(std::move(m));
  }
}

// A fluid region's `material`: the index of the material it names (default: [fluid]).
int region_material(const Section& s, const Scene& scene) {
  if (!s.has("material")) return 0;
  const std::string name = s.text("material");
  std::vector<std::string> names;
  for (std::size_t k = 0; k < scene.materials.size(); ++k) {
    if (scene.materials[k].name == name) return static_cast<int>(k);
    names.push_back(scene.materials[k].name);
  }
  s.fail("material", "expected the name of a material: " + join(names, true));
}

void read_physics(const Section& s, Scene& scene) {
  s.allow({"gravity", "sigma", "boundary", "viscosity", "density_diffusion", "shifting"});
  scene.gravity = s.pair("gravity", "m/s^2", scene.gravity);
  scene.sigma = s.integer("sigma", kSigma, scene.sigma);
  scene.boundary = read_effect(s, "boundary", "boundary", scene.boundary.name);
  if (const auto viscosity = s.optional_section("viscosity"))
    scene.viscosity = read_effect(*viscosity, "model", "viscosity", std::nullopt, true);
  if (const auto diffusion = s.optional_section("density_diffusion"))
    scene.density_diffusion = read_effect(*diffusion, "model", "density_diffusion", std::nullopt, true);
  if (const auto shifting = s.optional_section("shifting"))
    scene.shifting = read_effect(*shifting, "model", "shifting", std::nullopt, true);
}

void read_time(const Section& s, Scene& scene) {
  s.allow({"integrator", "cfl", "dt"});
  scene.integrator = read_effect(s, "integrator", "integrator", scene.integrator.name);
  scene.cfl = s.number("cfl", kCfl, "", scene.cfl);
  scene.dt_fixed = s.optional_number("dt", kPositive, "s");
}

void read_domain(const Section& s, Scene& scene) {
  s.allow({"min", "max", "periodic", "outflow"});
  std::tie(scene.domain_min, scene.domain_max) = s.box("m");
  scene.outflow = s.choice("outflow", kOutflows, scene.outflow);
  for (const std::string& axis : s.texts("periodic")) {
    if (axis != "x" && axis != "z") s.fail("periodic", "expected an array of axis names, \"x\" and/or \"z\"");
    scene.periodic[axis == "x" ? 0 : 1] = true;
  }
}

void read_failure(const Section& s, Scene& scene) {
  s.allow({"density_min", "density_max"});
  constexpr std::string_view kRatio = "ratio of rho0";
  scene.density_min_ratio =
      s.number("density_min", kBetweenZeroAndOne, kRatio, scene.density_min_ratio);
  scene.density_max_ratio = s.number("density_max", kAboveOne, kRatio, scene.density_max_ratio);
}

void read_output(const Section& s, Scene& scene) {
  s.allow({"snapshot_interval", "series_interval", "fields"});
  if (s.has("fields")) scene.output_fields = s.texts("fields");
  scene.snapshot_interval = s.number("snapshot_interval", kNonNegative, "s", scene.snapshot_interval);
  scene.series_interval = s.number("series_interval", kNonNegative, "s", scene.series_interval);
}

WallShape read_wall(const Section& s) {
  WallShape wall;
  wall.shape = s.choice("shape", kWallShapes);
  if (wall.shape == WallShape::Shape::box) {
    s.allow({"shape", "min", "max", "open_top", "velocity"});
    std::tie(wall.min, wall.max) = s.box("m");
    wall.open_top = s.flag("open_top", wall.open_top);
  } else if (wall.shape == WallShape::Shape::polyline) {
    s.allow({"shape", "points", "side", "velocity"});
    wall.points = s.pairs("points", 2, "m");
    wall.side = s.choice("side", kPolylineSides, WallShape::Side::left);
  } else {
    s.allow({"shape", "center", "radius", "start_deg", "end_deg", "side", "velocity"});
    wall.center = s.pair("center", "m");
    wall.radius = s.number("radius", kPositive, "m");
    wall.start_deg = s.number("start_deg", kAnyNumber, "deg", wall.start_deg);
    wall.end_deg = s.number("end_deg", kAnyNumber, "deg", wall.end_deg);
    wall.side = s.choice("side", kArcSides, WallShape::Side::inside);
  }
  wall.velocity = s.pair("velocity", "m/s", wall.velocity);
  return wall;
}

FluidRegion read_fluid_region(const Section& s) {
  FluidRegion region;
  region.shape = s.choice("shape", kRegionShapes);
  if (region.shape == FluidRegion::Shape::rectangle) {
    s.allow({"shape", "min", "max", "surface", "material"});
    std::tie(region.min, region.max) = s.box("m");
  } else {
    s.allow({"shape", "points", "surface", "material"});
    region.points = s.pairs("points", 3, "m");
  }
  region.surface = s.optional_number("surface", kAnyNumber, "m");
  return region;
}

// Lower-left and upper-right corners of the region's bounding box.
std::pair<Vec2, Vec2> bounding_box(const FluidRegion& region) {
  if (region.shape == FluidRegion::Shape::rectangle) return {region.min, region.max};
  Vec2 min = region.points.front(), max = min;
  for (const Vec2& p : region.points) {
    for (int axis = 0; axis < 2; ++axis) {
      min[axis] = std::min(min[axis], p[axis]);
      max[axis] = std::max(max[axis], p[axis]);
    }
  }
  return {min, max};
}

// Particles seeded outside the domain would be lost at once, so refuse such regions.
void check_inside_domain(const Section& s, const FluidRegion& region, const Scene& scene) {
  const auto [min, max] = bounding_box(region);
  const bool inside = min[0] >= scene.domain_min[0] && min[1] >= scene.domain_min[1] &&
                      max[0] <= scene.domain_max[0] && max[1] <= scene.domain_max[1];
  if (!inside)
    s.fail_here("expected to lie inside the domain " + format(scene.domain_min) + " to " +
                format(scene.domain_max) + ", but its bounding box is " + format(min) + " to " +
                format(max));
}

// "t,vx,vz[,omega]" (velocity) or "t,x,z[,angle]" (displacement from the start, angle in
// degrees) with a header row; '#' lines are comments. Times start at 0 and increase.
void read_motion_file(const Section& s, const std::string& scene_file, BodySpec& body) {
  const std::string name = s.text("motion_file");
  const std::filesystem::path path =
      std::filesystem::path(scene_file).parent_path() / std::filesystem::path(name);
  std::ifstream in(path);
  if (!in || std::filesystem::is_directory(path))
    s.fail("motion_file", "cannot read " + path.string() + "; expected a CSV file (path relative to the scene file)");
  const std::string where = path.string();
  std::string line;
  int line_no = 0;
  while (std::getline(in, line) && (++line_no, line.empty() || line[0] == '#')) {
  }
  if (line.rfind("t,vx,vz", 0) == 0) body.series_kind = BodySpec::Series::velocity;
  else if (line.rfind("t,x,z", 0) == 0) body.series_kind = BodySpec::Series::position;
  else
    throw SceneError(where + ":" + std::to_string(line_no) +
                     ": expected a header row \"t,vx,vz[,omega]\" or \"t,x,z[,angle]\", not \"" + line + "\"");
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    MotionSample m;
    if (!(row >> m.t >> m.a >> m.b)) throw SceneError(where + ":" + std::to_string(line_no) + ": expected 3 or 4 numbers");
    if (!(row >> m.c)) m.c = 0;
    const bool first = body.series.empty();
    if (first && m.t != 0) throw SceneError(where + ":" + std::to_string(line_no) + ": the series must start at t = 0");
    if (!first && !(m.t > body.series.back().t))
      throw SceneError(where + ":" + std::to_string(line_no) + ": times must increase");
    body.series.push_back(m);
  }
  if (body.series.empty()) throw SceneError(where + ": expected at least one data row");
}

BodySpec read_body(const Section& s, const std::string& scene_file) {
  BodySpec body;
  body.name = s.text("name");
  if (body.name.empty()) s.fail("name", "expected a non-empty string");
  body.shape = s.choice("shape", kBodyShapes);
  body.motion = s.choice("motion", kBodyMotions, body.motion);
  if (body.shape == BodySpec::Shape::circle) {
    s.allow({"name", "shape", "center", "radius", "density", "mass", "angle", "velocity", "omega", "motion",
             "motion_file", "surface_pressure"});
    body.center = s.pair("center", "m");
    body.radius = s.number("radius", kPositive, "m");
  } else {
    s.allow({"name", "shape", "points", "density", "mass", "angle", "velocity", "omega", "motion", "motion_file",
             "surface_pressure"});
    body.points = s.pairs("points", 3, "m");
  }
  body.density = s.optional_number("density", kPositive, "kg/m^3");
  body.mass = s.optional_number("mass", kPositive, "kg per metre of depth");
  if (body.density && body.mass) s.fail("mass", "expected either density or mass, not both");
  if (body.motion == BodySpec::Motion::free && !body.density && !body.mass)
    s.fail_here("a free body needs density (kg/m^3) or mass (kg per metre of depth)");
  body.angle_deg = s.number("angle", kAnyNumber, "deg", body.angle_deg);
  body.velocity = s.pair("velocity", "m/s", body.velocity);
  body.omega = s.number("omega", kAnyNumber, "rad/s, anticlockwise", body.omega);
  if (body.motion != BodySpec::Motion::imposed && s.has("motion_file"))
    s.fail("motion_file", "expected only with motion = \"imposed\"");
  if (body.motion == BodySpec::Motion::imposed && s.has("motion_file")) read_motion_file(s, scene_file, body);
  body.surface_pressure = s.choice("surface_pressure", kSurfacePressures, BodySpec::SurfacePressure::none);
  return body;
}

Probe read_probe(const Section& s) {
  Probe probe;
  probe.name = s.text("name");
  probe.type = s.choice("type", kProbeTypes);
  if (probe.type == Probe::Type::pressure) {
    s.allow({"name", "type", "position", "method", "body"});
    probe.position = s.pair("position", "m");
    probe.method = s.choice("method", kPressureMethods, probe.method);
  } else if (probe.type == Probe::Type::height) {
    s.allow({"name", "type", "x"});
    probe.x = s.number("x", kAnyNumber, "m");
  } else if (probe.type == Probe::Type::front) {
    s.allow({"name", "type", "z"});
    probe.z = s.number("z", kAnyNumber, "m", probe.z);
  } else {
    s.allow({"name", "type", "from", "to", "method"});
    probe.from = s.pair("from", "m");
    probe.to = s.pair("to", "m");
    probe.method = s.choice("method", kPressureMethods, probe.method);
  }
  return probe;
}

void read_walls(const Section& root, Scene& scene) {
  for (const Section& s : root.sections("walls", 0)) scene.walls.push_back(read_wall(s));
}

void read_fluid_regions(const Section& root, Scene& scene) {
  for (const Section& s : root.sections("fluid_regions", 0)) {
    scene.fluid.push_back(read_fluid_region(s));
    scene.fluid.back().material = region_material(s, scene);
    check_inside_domain(s, scene.fluid.back(), scene);
  }
}

void read_contact(const Section& s, Scene& scene) {
  const EffectChoice c = read_effect(s, "model", "contact", std::nullopt, true);
  scene.contact = ContactSpec{c.name, c["restitution"], c.get("friction", 1.0), c.get("coulomb", 0.0),
                              c.get("curvature", 0.0) != 0, c.get("zone", scene.dx)};
}

// A pressure probe may ride on a body: `body` names it, `position` is where it is at t = 0.
int probe_body(const Section& s, const Scene& scene) {
  if (!s.has("body")) return -1;
  const std::string name = s.text("body");
  std::vector<std::string> names;
  for (std::size_t k = 0; k < scene.bodies.size(); ++k) {
    if (scene.bodies[k].name == name) return static_cast<int>(k);
    names.push_back(scene.bodies[k].name);
  }
  s.fail("body", "expected the name of a body; the scene's bodies: " + (names.empty() ? "none" : join(names, true)));
}

// Probe names label output columns, so they must be unique and non-empty.
void read_probes(const Section& root, Scene& scene) {
  std::map<std::string, std::string> first_use;  // name → the probe that took it
  for (const Section& s : root.sections("probes", 0)) {
    Probe probe = read_probe(s);
    probe.body = probe_body(s, scene);
    if (probe.name.empty()) s.fail("name", "expected a non-empty string");
    const auto [taken, fresh] = first_use.emplace(probe.name, s.name());
    if (!fresh) s.fail("name", "expected a unique name; " + taken->second + " already uses it");
    scene.probes.push_back(std::move(probe));
  }
}

// Body names label output files, so they must be unique; bodies start inside the domain.
void read_bodies(const Section& root, Scene& scene) {
  std::map<std::string, std::string> first_use;
  for (const Section& s : root.sections("bodies", 0)) {
    BodySpec body = read_body(s, scene.path);
    const auto [taken, fresh] = first_use.emplace(body.name, s.name());
    if (!fresh) s.fail("name", "expected a unique name; " + taken->second + " already uses it");
    FluidRegion box;  // the body's bounding box, checked like a fluid region
    box.shape = FluidRegion::Shape::polygon;
    box.points = body.shape == BodySpec::Shape::polygon ? body.points
                                         : std::vector<Vec2>{{body.center[0] - body.radius, body.center[1] - body.radius},
                                                             {body.center[0] + body.radius, body.center[1] + body.radius}};
    check_inside_domain(s, box, scene);
    scene.bodies.push_back(std::move(body));
  }
}

Scene read_scene(const Section& root, const std::string& file) {
  root.allow({"case", "particles", "fluid", "materials", "physics", "time", "domain", "failure", "output",
              "walls", "fluid_regions", "bodies", "contact", "probes", "initial_flow"});
  Scene scene;
  read_case(root.section("case"), scene);
  read_particles(root.section("particles"), scene);
  read_materials(root, scene);
  read_physics(root.section("physics"), scene);
  read_time(root.section("time"), scene);
  read_domain(root.section("domain"), scene);
  read_failure(root.section("failure"), scene);
  read_output(root.section("output"), scene);
  read_walls(root, scene);
  read_fluid_regions(root, scene);
  scene.path = file;
  read_bodies(root, scene);
  if (scene.fluid.empty() && scene.bodies.empty())
    root.fail("fluid_regions", "required key is missing; expected at least 1 [[fluid_regions]] table(s) (or a body)");
  if (const auto contact = root.optional_section("contact")) read_contact(*contact, scene);
  if (const auto flow = root.optional_section("initial_flow"))
    scene.initial_flow = read_effect(*flow, "model", "initial_flow", std::nullopt, true);
  read_probes(root, scene);
  return scene;
}

// ---- parsing and --set overrides ----

[[noreturn]] void bad_override(const std::string& file, const std::string& spec,
                               const std::string& problem) {
  throw SceneError(file + ": --set " + spec + ": " + problem);
}

// VALUE of "key=VALUE", parsed as the single entry of a one-line document.
toml::table parse_override_value(const std::string& value, const std::string& spec,
                                 const std::string& file) {
  toml::table document;
  try {
    document = toml::parse("value = " + value, kOverrideSource);
  } catch (const toml::parse_error& error) {
    bad_override(file, spec, "VALUE is not a TOML value (strings need quotes): " +
                                 std::string(error.description()));
  }
  if (document.size() != 1) bad_override(file, spec, "VALUE must be a single TOML value");
  return document;
}

// The array element a numeric --set segment names; anything else cannot be stepped into.
std::size_t element_index(const toml::node& node, const std::string& segment,
                          const std::string& spec, const std::string& file) {
  std::size_t index = 0;
  const char* end = segment.data() + segment.size();
  const auto [stop, error] = std::from_chars(segment.data(), end, index);
  const toml::array* array = node.as_array();
  if (!array || error != std::errc() || stop != end || index >= array->size())
    bad_override(file, spec, "\"" + segment + "\" is neither a table key nor an existing array index");
  return index;
}

// The node one segment of a --set key leads to: a table's entry (created if absent, so an
// override can add an optional table) or, for a numeric segment, an array element.
toml::node& step(toml::node& node, const std::string& segment, const std::string& spec,
                 const std::string& file) {
  if (toml::table* table = node.as_table()) return table->emplace<toml::table>(segment).first->second;
  return *node.as_array()->get(element_index(node, segment, spec, file));
}

// Sets the last segment of a --set key: a table entry or an existing array element.
void assign(toml::node& parent, const std::string& segment, toml::node&& value,
            const std::string& spec, const std::string& file) {
  if (toml::table* table = parent.as_table()) {
    table->insert_or_assign(segment, std::move(value));
    return;
  }
  const auto index = static_cast<std::ptrdiff_t>(element_index(parent, segment, spec, file));
  toml::array& array = *parent.as_array();
  array.replace(array.cbegin() + index, std::move(value));
}

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> segments;
  std::istringstream in(key);
  for (std::string segment; std::getline(in, segment, '.');) segments.push_back(segment);
  return segments;
}

void apply_override(toml::table& document, const std::string& spec, const std::string& file) {
  const std::size_t equals = spec.find('=');
  if (equals == std::string::npos || equals == 0) bad_override(file, spec, "expected dotted.key=VALUE");
  toml::table value = parse_override_value(spec.substr(equals + 1), spec, file);
  const std::vector<std::string> segments = split_key(spec.substr(0, equals));
  toml::node* target = &document;
  for (std::size_t i = 0; i + 1 < segments.size(); ++i) target = &step(*target, segments[i], spec, file);
  assign(*target, segments.back(), std::move(*value.get("value")), spec, file);
}

}  // namespace

Scene load_scene_text(const std::string& text, const std::string& name,
                      const std::vector<std::string>& overrides) {
  toml::table document = parse_document(text, name);
  for (const std::string& spec : overrides) apply_override(document, spec, name);
  Scene scene = read_scene(Section(document, "", name), name);
  std::ostringstream resolved;
  resolved << document;
  scene.source_text = resolved.str();
  return scene;
}

Scene load_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  return load_scene_text(read_text_file(path, "scene file"), path, overrides);
}

}  // namespace keel
