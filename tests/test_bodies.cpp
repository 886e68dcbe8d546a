// Unit tests of bodies/ and coupling/: shape mass properties and sampling, prescribed motion,
// the Bullet side's 2D conventions (signs, planar motion, exact dt), and [[bodies]] scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bodies/body_shape.hpp"
#include "bodies/bullet_world.hpp"
#include "coupling/imposed_motion.hpp"
#include "sph/geometry.hpp"
#include "scene/scene_loader.hpp"

namespace keel {
namespace {

BodySpec polygon(std::vector<Vec2> points, double angle_deg = 0) {
  BodySpec b;
  b.name = std::string(1, 'b');  // not = "b": GCC 12 warns falsely (-Wrestrict) on that assignment here
  b.shape = BodySpec::Shape::polygon;
  b.points = std::move(points);
  b.angle_deg = angle_deg;
  return b;
}

BodySpec circle(double r) {
  BodySpec b;
  b.name.assign("cylinder");
  b.shape = BodySpec::Shape::circle;
  b.center = {1.0, 2.0};
  b.radius = r;
  return b;
}

TEST(BodyShape, RectangleMassProperties) {
  const BodyShape s(polygon({{0, 0}, {0.4, 0}, {0.4, 0.2}, {0, 0.2}}));
  EXPECT_NEAR(s.area(), 0.08, 1e-14);
  EXPECT_NEAR(s.centroid()[0], 0.2, 1e-14);
  EXPECT_NEAR(s.centroid()[1], 0.1, 1e-14);
  EXPECT_NEAR(s.polar_moment(), 0.08 * (0.16 + 0.04) / 12, 1e-14);  // A (a² + b²) / 12
}

TEST(BodyShape, ClockwiseOutlineAndRotationKeepMassProperties) {
  const BodyShape cw(polygon({{0, 0}, {0, 0.2}, {0.4, 0.2}, {0.4, 0}}, 30.0));
  EXPECT_NEAR(cw.area(), 0.08, 1e-14);
  EXPECT_NEAR(cw.polar_moment(), 0.08 * 0.2 / 12, 1e-14);
  EXPECT_NEAR(cw.centroid()[0], 0.2, 1e-14);
  // rotated 30° about the centroid: the first corner moved there
  const double a = std::numbers::pi / 6;
  bool found = false;
  for (const Vec2& q : cw.outline())
    found |= std::hypot(q[0] - (0.2 + std::cos(a) * -0.2 - std::sin(a) * -0.1),
                        q[1] - (0.1 + std::sin(a) * -0.2 + std::cos(a) * -0.1)) < 1e-12;
  EXPECT_TRUE(found);
}

TEST(BodyShape, TriangleCentroidAndInertia) {
  const BodyShape s(polygon({{0, 0}, {0.3, 0}, {0, 0.6}}));
  EXPECT_NEAR(s.area(), 0.09, 1e-14);
  EXPECT_NEAR(s.centroid()[0], 0.1, 1e-14);
  EXPECT_NEAR(s.centroid()[1], 0.2, 1e-14);
  // right triangle legs b, h about its centroid: A (b² + h²) / 18
  EXPECT_NEAR(s.polar_moment(), 0.09 * (0.09 + 0.36) / 18, 1e-14);
}

TEST(BodyShape, SelfCrossingPolygonIsRejected) {
  EXPECT_THROW(BodyShape(polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}})), SceneError);
}

TEST(BodyShape, CircleMassProperties) {
  const BodyShape s(circle(0.1));
  EXPECT_NEAR(s.area(), std::numbers::pi * 0.01, 1e-15);
  EXPECT_NEAR(s.polar_moment(), 0.5 * s.area() * 0.01, 1e-15);
  EXPECT_TRUE(s.inside(1.05, 2.05));
  EXPECT_FALSE(s.inside(1.08, 2.08));
}

// Every boundary particle sits inside the shape at a layer depth (k + ½) dx, and no two are
// closer than half a spacing.
void expect_layers(const BodyShape& s, double dx, int layers) {
  const auto pts = s.boundary_particles(dx, layers);
  ASSERT_FALSE(pts.empty());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    ASSERT_TRUE(s.inside(pts[i][0], pts[i][1]));
    const double depth = s.distance_to_surface(pts[i][0], pts[i][1]) / dx - 0.5;
    EXPECT_NEAR(depth, std::round(depth), 0.06) << i;
    EXPECT_LT(depth, layers);
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE(std::hypot(pts[i][0] - pts[j][0], pts[i][1] - pts[j][1]), 0.5 * dx);
  }
}

TEST(BodyShape, BoundaryParticlesFollowTheSurfaceInLayers) {
  expect_layers(BodyShape(circle(0.1)), 0.01, 3);
  expect_layers(BodyShape(polygon({{0.8, 0.8}, {1.05, 0.944}, {1.05, 1.044}, {0.55, 1.044}, {0.55, 0.944}})), 0.01, 3);
}

TEST(BodyShape, SurfacePointsHaveOutwardNormals) {
  const BodyShape s(polygon({{0, 0}, {0.4, 0}, {0.4, 0.2}, {0, 0.2}}));
  const auto pts = s.surface_points(0.05);
  EXPECT_EQ(pts.size(), 24u);
  for (const auto& q : pts) {
    EXPECT_FALSE(s.inside(q.x + 0.01 * q.nx, q.z + 0.01 * q.nz));
    EXPECT_TRUE(s.inside(q.x - 0.01 * q.nx, q.z - 0.01 * q.nz));
  }
  EXPECT_NEAR(pts.back().s, 1.2 - 0.025, 1e-12);
}

BodyState at_rest(double x, double z) { return {x, z, 0, 0, 0, 0}; }

TEST(ImposedMotion, ConstantVelocity) {
  BodySpec spec = circle(0.1);
  const ImposedMotion m(spec, {1.0, 2.0, 0.1, 3.0, -6.0, 0.5});
  const BodyState s = m.at(0.25);
  EXPECT_DOUBLE_EQ(s.x, 1.75);
  EXPECT_DOUBLE_EQ(s.z, 0.5);
  EXPECT_DOUBLE_EQ(s.angle, 0.225);
  EXPECT_DOUBLE_EQ(s.vz, -6.0);
}

TEST(ImposedMotion, VelocitySeriesIsIntegratedExactly) {
  BodySpec spec = circle(0.1);
  spec.series_kind = BodySpec::Series::velocity;
  spec.series = {{0, 0, 0, 0}, {1, 2, -1, 0}, {2, 2, -1, 1}};  // vx ramps 0 → 2, then holds
  const ImposedMotion m(spec, at_rest(0, 0));
  EXPECT_NEAR(m.at(0.5).x, 0.25, 1e-15);  // ∫ 2t dt
  EXPECT_NEAR(m.at(0.5).vx, 1.0, 1e-15);
  EXPECT_NEAR(m.at(1.5).x, 1.0 + 2 * 0.5, 1e-15);
  EXPECT_NEAR(m.at(1.5).angle, 0.125, 1e-15);
  EXPECT_NEAR(m.at(3.0).x, 1.0 + 2 * 2.0, 1e-15);  // the last velocity holds
  EXPECT_NEAR(m.at(3.0).z, -0.5 - 2.0, 1e-15);
}

TEST(ImposedMotion, DisplacementSeriesIsDifferentiated) {
  BodySpec spec = circle(0.1);
  spec.series_kind = BodySpec::Series::position;
  spec.series = {{0, 0, 0, 0}, {0.5, 0.1, -0.2, 90}};
  const ImposedMotion m(spec, at_rest(1, 1));
  EXPECT_NEAR(m.at(0.25).x, 1.05, 1e-15);
  EXPECT_NEAR(m.at(0.25).vz, -0.4, 1e-15);
  EXPECT_NEAR(m.at(0.25).omega, std::numbers::pi, 1e-14);
  EXPECT_NEAR(m.at(1.0).z, 0.8, 1e-15);
  EXPECT_EQ(m.at(1.0).vz, 0.0);  // the body stops at the end of the series
}

// Bullet's +y rotation turns x towards −z: the world must still report 2D anticlockwise angles,
// keep the motion planar, and take one step of exactly dt.
TEST(BulletWorld, TwoDimensionalConventions) {
  BulletWorld world({0.0, -9.81});
  const BodyShape shape(polygon({{0, 0}, {0.4, 0}, {0.4, 0.2}, {0, 0.2}}));
  const int k = world.add(shape, BodySpec::Motion::free, 2.0, 0.05, at_rest(0.2, 0.1));
  world.set_load(k, 4.0, 2.0 * 9.81, 0.1);  // gravity balanced; push along x; anticlockwise torque
  const double dt = 1e-3;
  world.step(dt);
  const BodyState s = world.state(k);
  EXPECT_NEAR(s.vx, 2.0 * dt, 1e-14);        // F / m dt
  EXPECT_NEAR(s.vz, 0.0, 1e-14);
  EXPECT_NEAR(s.omega, 0.1 / 0.05 * dt, 1e-14);  // τ / I dt, positive = anticlockwise
  EXPECT_NEAR(s.x, 0.2 + s.vx * dt, 1e-14);   // semi-implicit Euler
  EXPECT_NEAR(s.angle, s.omega * dt, 1e-14);
  for (int i = 0; i < 1000; ++i) {
    world.set_load(k, 0, 0, 0.0);
    world.step(dt);
  }
  EXPECT_NEAR(world.state(k).vz, -9.81 * 1000 * dt, 1e-9);  // free fall
  EXPECT_NEAR(world.state(k).angle, 1001 * s.omega * dt, 1e-9);
}

TEST(BulletWorld, AngleIsContinuousPastHalfATurn) {
  BulletWorld world({0.0, 0.0});
  const BodyShape shape(circle(0.1));
  const int k = world.add(shape, BodySpec::Motion::free, 1.0, 0.005, {1.0, 2.0, 0, 0, 0, 10.0});
  for (int i = 0; i < 1000; ++i) world.step(1e-3);
  EXPECT_NEAR(world.state(k).angle, 10.0, 1e-9);
}

// Bullet's static walls and the wall particles come from one description (sph/wall_geometry):
// a body on the fluid side of each kind of wall meets the wall at the gap it has to the surface,
// with the normal pointing away from the wall's particles.
TEST(BulletWorld, WallsFaceTheFluidLikeTheirParticles) {
  auto wall = [](WallShape::Shape shape, WallShape::Side side) {
    WallShape w;
    w.shape = shape, w.side = side;
    w.points = {{0, 0}, {1, 0}};
    w.min = {0, 0}, w.max = {1, 1};
    w.radius = 0.3;
    return w;
  };
  using S = WallShape::Shape;
  using Side = WallShape::Side;
  const struct { WallShape wall; Vec2 body; } cases[] = {
      {wall(S::polyline, Side::left), {0.5, -0.05}}, {wall(S::polyline, Side::right), {0.5, 0.05}},
      {wall(S::arc, Side::inside), {0.35, 0}},       {wall(S::arc, Side::outside), {0.25, 0}},
      {wall(S::box, Side::left), {0.5, 0.05}},       {wall(S::box, Side::left), {0.05, 0.5}},
      {wall(S::box, Side::left), {0.95, 0.5}}};
  const double dx = 0.01, radius = 0.03, gap = 0.02;
  const BodyShape ball(circle(radius));
  for (const auto& c : cases) {
    FluidScene s;
    s.path = "test", s.dx = dx, s.material().c0 = 20, s.domain_min = {-2, -2}, s.domain_max = {2, 2};
    s.walls = {c.wall};
    Particles p;
    build_particles(s, {dx, 1.5 * dx, 3 * dx, 3}, p);
    BulletWorld world({0.0, 0.0});
    world.add_walls(s.walls, 3 * dx, 1e-5, 0.05);
    const int k = world.add(ball, BodySpec::Motion::free, 1.0, 1.0, {c.body[0], c.body[1], 0, 0, 0, 0});
    std::vector<ContactPoint> found;
    world.contact_points(k, 0, 2 * gap, found);
    ASSERT_FALSE(found.empty()) << "wall " << static_cast<int>(c.wall.shape) << " body at " << c.body[0] << ", " << c.body[1];
    const ContactPoint& q = *std::min_element(found.begin(), found.end(), [](const ContactPoint& a, const ContactPoint& b) {
      return a.distance < b.distance;
    });
    EXPECT_NEAR(q.distance, gap, 1e-3);
    std::size_t nearest = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (std::hypot(p.x[i] - q.point[0], p.z[i] - q.point[1]) < std::hypot(p.x[nearest] - q.point[0], p.z[nearest] - q.point[1]))
        nearest = i;
    EXPECT_LT((p.x[nearest] - q.point[0]) * q.normal[0] + (p.z[nearest] - q.point[1]) * q.normal[1], -gap)
        << "the wall's particles lie behind the surface Bullet sees";
  }
}

// [[bodies]] input errors name the file, the key and what was expected.
const std::string kScene = R"([case]
t_end = 1.0
[particles]
dx = 0.01
[fluid]
c0 = 20.0
[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
[[fluid_regions]]
shape = "rectangle"
min = [0.0, 0.0]
max = [1.0, 0.5]
[[bodies]]
name = "box"
shape = "polygon"
points = [[0.4, 0.4], [0.6, 0.4], [0.6, 0.6], [0.4, 0.6]]
density = 500.0
)";

std::string error_of(const std::string& extra, const std::string& from = "", const std::string& to = "") {
  std::string text = kScene + extra;
  if (!from.empty()) text.replace(text.find(from), from.size(), to);
  try {
    load_scene_text(text, std::string(KEEL_SOURCE_DIR) + "/cases/test.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

void expect_mentions(const std::string& message, std::initializer_list<std::string> parts) {
  ASSERT_FALSE(message.empty()) << "no error";
  for (const auto& part : parts) EXPECT_NE(message.find(part), std::string::npos) << part << " not in: " << message;
}

TEST(BodyScene, LoadsABody) {
  const Scene s = load_scene_text(kScene, "test.toml");
  ASSERT_EQ(s.bodies.size(), 1u);
  EXPECT_EQ(s.bodies[0].motion, BodySpec::Motion::free);
  EXPECT_DOUBLE_EQ(*s.bodies[0].density, 500.0);
}

TEST(BodyScene, BadBodiesAreRejected) {
  expect_mentions(error_of("colour = 1\n"), {"test.toml", "bodies[0].colour", "unknown key"});
  expect_mentions(error_of("mass = 3.0\n"), {"bodies[0].mass", "either density or mass"});
  expect_mentions(error_of("", "density = 500.0\n", ""), {"bodies[0]", "density", "mass"});
  expect_mentions(error_of("motion = \"flying\"\n"), {"bodies[0].motion", "\"free\", \"imposed\", \"fixed\""});
  expect_mentions(error_of("", "[0.6, 0.6], [0.4, 0.6]", "[0.6, 1.6], [0.4, 0.6]"), {"bodies[0]", "inside the domain"});
  expect_mentions(error_of("[[bodies]]\nname = \"box\"\nshape = \"circle\"\ncenter = [0.2, 0.2]\nradius = 0.05\ndensity = 1.0\n"),
                  {"bodies[1].name", "unique"});
  expect_mentions(error_of("[[probes]]\nname = \"p\"\ntype = \"pressure\"\nposition = [0.5, 0.4]\nbody = \"hull\"\n"),
                  {"probes[0].body", "\"box\""});
}

TEST(BodyScene, MotionFileErrorsNameTheFile) {
  expect_mentions(error_of("motion_file = \"x.csv\"\n"), {"bodies[0].motion_file", "imposed"});
  expect_mentions(error_of("motion = \"imposed\"\nmotion_file = \"no_such.csv\"\n"),
                  {"bodies[0].motion_file", "no_such.csv", "cannot read"});
}

}  // namespace
}  // namespace keel
