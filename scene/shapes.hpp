// Plane geometry of the scene's shapes, for the checks the loader refuses a scene by (a shape
// outside the domain, a self-crossing polygon, two fluid regions or bodies that overlap) and for
// the pre-flight estimate (areas and lengths). Pure functions of the shapes' numbers.
#pragma once
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "sph/scene.hpp"

namespace keel::shapes {

struct Box {
  Vec2 min, max;
  bool contains(const Box& inner) const {
    return inner.min[0] >= min[0] && inner.min[1] >= min[1] && inner.max[0] <= max[0] && inner.max[1] <= max[1];
  }
};

Box points_box(const std::vector<Vec2>& points);
// The extent of a wall's surface (its particles lie up to its layers beyond it).
Box wall_box(const WallShape& w);
Box region_box(const FluidRegion& r);

double polygon_area(const std::vector<Vec2>& points);
double path_length(const std::vector<Vec2>& points, bool closed);

// The first two edges of the closed polygon that cross each other, as edge indices (edge i runs
// from point i to point i + 1).
std::optional<std::pair<std::size_t, std::size_t>> crossing_edges(const std::vector<Vec2>& points);

// Whether two shapes, given by their boxes and inside tests, share area: sampled on a grid of
// kOverlapSamples² points over the overlap of the boxes, so a sliver thinner than a grid step
// can pass unseen.
inline constexpr int kOverlapSamples = 128;
using InsideTest = std::function<bool(double x, double z)>;
bool overlap(const Box& a, const InsideTest& in_a, const Box& b, const InsideTest& in_b);

}  // namespace keel::shapes
