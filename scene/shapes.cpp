// Plane geometry of the scene's shapes; see shapes.hpp.
#include "scene/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace keel::shapes {
namespace {

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Proper crossing: each segment's ends on strictly opposite sides of the other.
bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  return cross(a, b, c) * cross(a, b, d) < 0 && cross(c, d, a) * cross(c, d, b) < 0;
}

// The arc's end points and the axis extremes (multiples of 90°) its sweep passes.
Box arc_box(const WallShape& w) {
  const double from = std::min(w.start_deg, w.end_deg), to = std::max(w.start_deg, w.end_deg);
  auto at = [&](double deg) {
    const double a = deg * std::numbers::pi / 180;
    return Vec2{w.center[0] + w.radius * std::cos(a), w.center[1] + w.radius * std::sin(a)};
  };
  std::vector<Vec2> points = {at(from), at(to)};
  if (to - from >= 360) return {{w.center[0] - w.radius, w.center[1] - w.radius}, {w.center[0] + w.radius, w.center[1] + w.radius}};
  const double first = std::ceil(from / 90) * 90;
  for (int k = 0; k < 4 && first + 90 * k <= to; ++k) points.push_back(at(first + 90 * k));
  return points_box(points);
}

}  // namespace

Box points_box(const std::vector<Vec2>& points) {
  Box box{points.front(), points.front()};
  for (const Vec2& p : points)
    for (int axis = 0; axis < 2; ++axis)
      box.min[axis] = std::min(box.min[axis], p[axis]), box.max[axis] = std::max(box.max[axis], p[axis]);
  return box;
}

Box wall_box(const WallShape& w) {
  if (w.shape == WallShape::Shape::box) return {w.min, w.max};
  if (w.shape == WallShape::Shape::polyline) return points_box(w.points);
  return arc_box(w);
}

Box region_box(const FluidRegion& r) {
  return r.shape == FluidRegion::Shape::rectangle ? Box{r.min, r.max} : points_box(r.points);
}

double polygon_area(const std::vector<Vec2>& points) {
  double twice = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2& a = points[i];
    const Vec2& b = points[(i + 1) % points.size()];
    twice += a[0] * b[1] - b[0] * a[1];
  }
  return std::abs(twice) / 2;
}

double path_length(const std::vector<Vec2>& points, bool closed) {
  double length = 0;
  const std::size_t edges = closed ? points.size() : points.size() - 1;
  for (std::size_t i = 0; i < edges; ++i) {
    const Vec2& a = points[i];
    const Vec2& b = points[(i + 1) % points.size()];
    length += std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  return length;
}

std::optional<std::pair<std::size_t, std::size_t>> crossing_edges(const std::vector<Vec2>& points) {
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (segments_cross(points[i], points[(i + 1) % n], points[j], points[(j + 1) % n])) return std::pair{i, j};
    }
  return std::nullopt;
}

bool overlap(const Box& a, const InsideTest& in_a, const Box& b, const InsideTest& in_b) {
  const Vec2 lo{std::max(a.min[0], b.min[0]), std::max(a.min[1], b.min[1])};
  const Vec2 hi{std::min(a.max[0], b.max[0]), std::min(a.max[1], b.max[1])};
  if (!(hi[0] > lo[0] && hi[1] > lo[1])) return false;  // boxes that only touch share no area
  const double sx = (hi[0] - lo[0]) / kOverlapSamples, sz = (hi[1] - lo[1]) / kOverlapSamples;
  for (int i = 0; i < kOverlapSamples; ++i)
    for (int j = 0; j < kOverlapSamples; ++j) {
      const double x = lo[0] + (i + 0.5) * sx, z = lo[1] + (j + 0.5) * sz;
      if (in_a(x, z) && in_b(x, z)) return true;
    }
  return false;
}

}  // namespace keel::shapes
