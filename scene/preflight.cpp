// Pre-flight estimate of a scene; see preflight.hpp. Every figure is computed in double from the
// scene's shapes, so a dx of 1e-300 or an arc of radius 1e300 gives a huge number to refuse, not
// a loop or an allocation.
#include "scene/preflight.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "scene/shapes.hpp"
#include "sph/discretisation.hpp"

namespace keel {
namespace {

using shapes::path_length;
using shapes::polygon_area;

// The length of the wall's surface; its particles fill `layers` rows along it.
double wall_length(const WallShape& w) {
  const double width = w.max[0] - w.min[0], height = w.max[1] - w.min[1];
  switch (w.shape) {
    case WallShape::Shape::box: return (w.open_top ? 1 : 2) * width + 2 * height;
    case WallShape::Shape::polyline: return path_length(w.points, false);
    case WallShape::Shape::arc: return std::abs(w.end_deg - w.start_deg) * std::numbers::pi / 180 * w.radius;
  }
  return 0;
}

double region_area(const FluidRegion& r) {
  if (r.shape == FluidRegion::Shape::rectangle) return (r.max[0] - r.min[0]) * (r.max[1] - r.min[1]);
  return polygon_area(r.points);
}

// A body's particles fill its boundary layers, or all of it when it is thinner than they are.
double body_particles(const BodySpec& b, const Discretisation& d) {
  const bool circle = b.shape == BodySpec::Shape::circle;
  const double area = circle ? std::numbers::pi * b.radius * b.radius : polygon_area(b.points);
  const double outline = circle ? 2 * std::numbers::pi * b.radius : path_length(b.points, true);
  return std::min(area, outline * d.wall_layers * d.dx) / (d.dx * d.dx);
}

// The smallest time-step limit the solver applies that is known before the run: the acoustic
// one at c0, the force one at gravity, the viscous one of a laminar viscosity (as choose_dt in
// sph/simulation.cpp; the flow can only make the step smaller).
void estimate_dt(const Scene& s, const Discretisation& d, Preflight& e) {
  if (s.dt_fixed) {
    e.dt = *s.dt_fixed, e.dt_limit = "fixed";
    return;
  }
  double c0 = 0;
  for (const MaterialSpec& m : s.materials) c0 = std::max(c0, m.c0);
  e.dt = s.cfl * d.h / c0, e.dt_limit = "acoustic";
  const double g = std::hypot(s.gravity[0], s.gravity[1]);
  if (g > 0 && s.cfl * std::sqrt(d.h / g) < e.dt) e.dt = s.cfl * std::sqrt(d.h / g), e.dt_limit = "force";
  if (s.viscosity.has("nu") && 0.125 * d.h * d.h / s.viscosity["nu"] < e.dt)
    e.dt = 0.125 * d.h * d.h / s.viscosity["nu"], e.dt_limit = "viscous";
}

void estimate_output(const Scene& s, Preflight& e) {
  constexpr double kBytesPerValue = 8, kCsvBytesPerValue = 16;
  e.snapshots = 2 + (s.snapshot_interval > 0 ? std::floor(s.t_end / s.snapshot_interval) : 0);
  const double fields = 2 + static_cast<double>(s.output_fields.size());
  const double rows = s.series_interval > 0 ? s.t_end / s.series_interval : e.steps;
  const double columns = 10 + static_cast<double>(s.probes.size()) + 18 * static_cast<double>(s.bodies.size());
  e.output_bytes = e.snapshots * e.particles() * fields * kBytesPerValue + rows * columns * kCsvBytesPerValue;
}

// A dx of 1e-300 makes counts overflow to inf: say so in numbers.
constexpr const char* kBeyondDouble = "more than 1e308";

std::string bytes_text(double bytes) {
  if (!std::isfinite(bytes)) return std::string(kBeyondDouble) + " B";
  const char* units[] = {"B", "kB", "MB", "GB", "TB"};
  int k = 0;
  while (bytes >= 1000 && k < 4) bytes /= 1000, ++k;
  char text[64];
  std::snprintf(text, sizeof text, "%.3g %s", bytes, units[k]);
  return text;
}

// A count: whole below 1e7, else three digits.
std::string count_text(double v) {
  if (!std::isfinite(v)) return kBeyondDouble;
  char text[32];
  std::snprintf(text, sizeof text, v < 1e7 ? "%.0f" : "%.3g", v);
  return text;
}

std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

}  // namespace

Preflight estimate(const Scene& s) {
  const Discretisation d = discretise(s);
  Preflight e;
  const double cell_area = d.dx * d.dx;
  for (const FluidRegion& r : s.fluid) e.fluid_particles += region_area(r) / cell_area;
  for (const WallShape& w : s.walls) e.wall_particles += wall_length(w) * d.wall_layers / d.dx;
  for (const BodySpec& b : s.bodies) e.body_particles += body_particles(b, d);
  e.cells = ((s.domain_max[0] - s.domain_min[0]) / d.support + 3) * ((s.domain_max[1] - s.domain_min[1]) / d.support + 3);
  e.memory_bytes = e.particles() * kBytesPerParticle + e.cells * kBytesPerCell;
  estimate_dt(s, d, e);
  e.steps = s.t_end / e.dt;
  estimate_output(s, e);
  return e;
}

double physical_memory_bytes() {
  return static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
}

void check_limits(const Scene& s, const Preflight& e, const PreflightLimits& limits) {
  const double max_memory = limits.max_memory_bytes > 0 ? limits.max_memory_bytes : kMemoryShare * physical_memory_bytes();
  const double max_steps = limits.max_steps > 0 ? limits.max_steps : kMaxSteps;
  // dx sets the particles and, with h_over_dx, the cells; the domain sets the cells
  const bool cells_rule = e.cells * kBytesPerCell > e.particles() * kBytesPerParticle;
  if (!(e.memory_bytes <= max_memory))
    throw SceneError(s.path + ": refused before allocating: the scene needs about " + bytes_text(e.memory_bytes) +
                     " (" + count_text(e.particles()) + " particles at " + count_text(kBytesPerParticle) +
                     " bytes, " + count_text(e.cells) + " cells of the kernel support over the domain), above the limit of " +
                     bytes_text(max_memory) + "; " + (cells_rule ? "shrink the domain" : "raise particles.dx") +
                     " or raise the limit with --max-memory GB");
  if (!(e.steps <= max_steps))
    throw SceneError(s.path + ": refused: about " + count_text(e.steps) + " steps of dt = " + number_text(e.dt) +
                     " s (" + e.dt_limit + " limit) to reach case.t_end = " + number_text(s.t_end) +
                     " s, above the limit of " + count_text(max_steps) +
                     " steps; shorten case.t_end, raise time.cfl or time.dt, or raise the limit with --max-steps N");
}

std::string describe(const Preflight& e) {
  std::ostringstream text;
  text << count_text(e.particles()) << " particles (" << count_text(e.fluid_particles) << " fluid, "
       << count_text(e.wall_particles) << " wall, " << count_text(e.body_particles) << " body), memory "
       << bytes_text(e.memory_bytes) << ", dt " << e.dt << " s (" << e.dt_limit << "), " << count_text(e.steps)
       << " steps, " << count_text(e.snapshots) << " snapshots, output " << bytes_text(e.output_bytes);
  return text.str();
}

std::string preflight_json(const Preflight& e) {
  std::ostringstream json;
  json.precision(6);
  json << "{\"particle_count\": " << e.particles() << ", \"fluid_particles\": " << e.fluid_particles
       << ", \"wall_particles\": " << e.wall_particles << ", \"body_particles\": " << e.body_particles
       << ", \"memory_bytes\": " << e.memory_bytes << ", \"dt\": " << e.dt << ", \"dt_limit\": \"" << e.dt_limit
       << "\", \"step_count\": " << e.steps << ", \"snapshot_count\": " << e.snapshots << ", \"output_bytes\": " << e.output_bytes
       << "}";
  return json.str();
}

}  // namespace keel
