// Particle generation from scene geometry: wall layers sampled at dx from boxes, polylines and
// circular arcs; fluid on a dx lattice in rectangles and polygons, hydrostatically initialised.
#pragma once
#include "sph/eos.hpp"
#include "sph/particles.hpp"
#include "sph/scene.hpp"

namespace keel {

// Number of wall layers needed so a fluid particle at the wall sees a full kernel support.
int wall_layers(double support, double dx);

// Fills `p` with wall and fluid particles; throws SceneError for fluid that overlaps a wall
// or lies outside the domain.
void build_particles(const Scene& s, const TaitEos& eos, double support, Particles& p);

}  // namespace keel
