// CellList (sph/cell_list.hpp): neighbour sets from for_each_neighbour equal brute force on
// random point sets (with points on cell edges and outside the grid), sort() is a stable
// permutation that moves every field together, and cell indices are sorted.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include "sph/cell_list.hpp"

namespace {

using namespace keel;
using IdSet = std::set<std::int64_t>;

struct Box {
  double xmin, zmin, xmax, zmax, cell;
};
// non-square, and the cell does not divide the box (the last cell row/column is partial)
constexpr Box kBox{-0.3, 0.1, 2.45, 1.2, 0.07};

// n random points; every fourth has x on a cell edge, every fifth z on a cell edge; `margin`
// cells beyond the box on every side are also sampled (points outside the grid).
Particles random_points(const Box& b, std::size_t n, unsigned seed, double margin = 0.0) {
  std::mt19937_64 rng(seed);
  const double m = margin * b.cell;
  std::uniform_real_distribution<double> ux(b.xmin - m, b.xmax + m), uz(b.zmin - m, b.zmax + m);
  const auto edge = [&](double v, double lo) { return lo + std::round((v - lo) / b.cell) * b.cell; };
  Particles p;
  for (std::size_t i = 0; i < n; ++i) {
    double x = ux(rng), z = uz(rng);
    if (i % 4 == 0) x = edge(x, b.xmin);
    if (i % 5 == 0) z = edge(z, b.zmin);
    p.add(x, z, 1000.0, 1.0, i % 3 == 0 ? Kind::wall : Kind::fluid);
  }
  return p;
}

IdSet brute_force(const Particles& p, std::size_t i, double radius) {
  IdSet s;
  for (std::size_t j = 0; j < p.size(); ++j) {
    const double dx = p.x[i] - p.x[j], dz = p.z[i] - p.z[j];
    if (j != i && dx * dx + dz * dz < radius * radius) s.insert(p.id[j]);
  }
  return s;
}

IdSet from_cell_list(const CellList& cl, const Particles& p, std::size_t i, double radius) {
  IdSet s;
  cl.for_each_neighbour(p, i, radius, [&](std::size_t j) {
    EXPECT_TRUE(s.insert(p.id[j]).second) << "neighbour visited twice";
  });
  return s;
}

// For every particle the two neighbour sets agree (and the test is not vacuous).
void expect_neighbours_match(const CellList& cl, const Particles& p, double radius) {
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const IdSet expected = brute_force(p, i, radius);
    EXPECT_EQ(from_cell_list(cl, p, i, radius), expected) << "particle id " << p.id[i];
    pairs += expected.size();
  }
  EXPECT_GT(pairs, p.size()) << "test is vacuous: too few neighbour pairs";
}

CellList make_list(const Box& b) { return CellList(b.xmin, b.zmin, b.xmax, b.zmax, b.cell); }

TEST(CellList, NeighboursMatchBruteForce) {
  for (unsigned seed : {1u, 2u, 3u, 17u}) {
    SCOPED_TRACE(seed);
    Particles p = random_points(kBox, 2000, seed);
    CellList cl = make_list(kBox);
    cl.sort(p);
    expect_neighbours_match(cl, p, kBox.cell);
    expect_neighbours_match(cl, p, 0.5 * kBox.cell);
  }
}

// Points on an exact lattice of cell edges: many pair distances are (to round-off) exactly
// the cell size, the worst case for cell assignment.
TEST(CellList, LatticeOnCellEdgesMatchesBruteForce) {
  Particles p;
  for (int i = 0; i * kBox.cell <= kBox.xmax - kBox.xmin; ++i)
    for (int k = 0; k * kBox.cell <= kBox.zmax - kBox.zmin; ++k)
      p.add(kBox.xmin + i * kBox.cell, kBox.zmin + k * kBox.cell, 1000.0, 1.0, Kind::fluid);
  CellList cl = make_list(kBox);
  cl.sort(p);
  expect_neighbours_match(cl, p, kBox.cell);
}

TEST(CellList, PointsOutsideGridAreClampedAndFindNeighbours) {
  for (unsigned seed : {5u, 6u}) {
    SCOPED_TRACE(seed);
    Particles p = random_points(kBox, 2000, seed, /*margin=*/4.0);
    // a few far away, and a close pair far away (must still see each other)
    p.add(kBox.xmax + 50.0, kBox.zmin - 30.0, 1000.0, 1.0, Kind::fluid);
    p.add(kBox.xmax + 50.0 + 0.3 * kBox.cell, kBox.zmin - 30.0, 1000.0, 1.0, Kind::fluid);
    p.add(kBox.xmin - 1e6, 0.5 * (kBox.zmin + kBox.zmax), 1000.0, 1.0, Kind::fluid);
    CellList cl = make_list(kBox);
    cl.sort(p);
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_LT(cl.cell_of(i), std::uint32_t(cl.nx() * cl.nz()));
    expect_neighbours_match(cl, p, kBox.cell);
  }
}

// Tag every field the sort keeps in order with a function of the stable id, sort, and check the
// tags followed (drho and the start-of-step copies are step scratch, not kept).
void tag_fields(Particles& p, std::size_t field) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double id = static_cast<double>(p.id[i]);
    p.vx[i] = 3 * id; p.vz[i] = -id; p.rho[i] = 1000 + id; p.p[i] = 7 * id; p.m[i] = 1 + id;
    p.ax[i] = 11 * id; p.az[i] = 13 * id;
    p.fields[field][i] = 31 * id;
    p.kind[i] = static_cast<std::uint8_t>(p.id[i] % 3);
  }
}

void expect_tags_followed(const Particles& p, std::size_t field) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double id = static_cast<double>(p.id[i]);
    EXPECT_EQ(p.vx[i], 3 * id); EXPECT_EQ(p.vz[i], -id); EXPECT_EQ(p.rho[i], 1000 + id);
    EXPECT_EQ(p.p[i], 7 * id); EXPECT_EQ(p.m[i], 1 + id); EXPECT_EQ(p.ax[i], 11 * id);
    EXPECT_EQ(p.az[i], 13 * id); EXPECT_EQ(p.fields[field][i], 31 * id);
    EXPECT_EQ(p.kind[i], static_cast<std::uint8_t>(p.id[i] % 3));
  }
}

TEST(CellList, SortIsPermutationMovingAllFields) {
  Particles p = random_points(kBox, 2000, 11, 1.0);
  p.allocate_work();
  const std::size_t field = p.add_field("tag", "1");
  tag_fields(p, field);
  std::vector<std::pair<double, double>> before;
  for (std::size_t i = 0; i < p.size(); ++i) before.emplace_back(p.x[i], p.z[i]);

  CellList cl = make_list(kBox);
  cl.sort(p);
  ASSERT_EQ(p.size(), before.size());
  std::vector<std::int64_t> ids(p.id);
  std::sort(ids.begin(), ids.end());
  for (std::size_t i = 0; i < ids.size(); ++i) ASSERT_EQ(ids[i], static_cast<std::int64_t>(i));
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.x[i], before[p.id[i]].first);
    EXPECT_EQ(p.z[i], before[p.id[i]].second);
  }
  expect_tags_followed(p, field);

  // move the particles and sort again: the list must be reusable
  std::mt19937_64 rng(99);
  std::normal_distribution<double> jitter(0.0, kBox.cell);
  for (std::size_t i = 0; i < p.size(); ++i) { p.x[i] += jitter(rng); p.z[i] += jitter(rng); }
  cl.sort(p);
  expect_tags_followed(p, field);
  expect_neighbours_match(cl, p, kBox.cell);
}

// cell_of is non-decreasing, matches the cell ranges, and the counting sort is stable
// (inside one cell the original order, i.e. increasing id, is kept).
TEST(CellList, CellIndicesSortedAndRangesConsistent) {
  Particles p = random_points(kBox, 2000, 23, 2.0);
  CellList cl = make_list(kBox);
  cl.sort(p);
  for (std::size_t i = 1; i < p.size(); ++i) {
    ASSERT_LE(cl.cell_of(i - 1), cl.cell_of(i)) << "at sorted position " << i;
    if (cl.cell_of(i - 1) == cl.cell_of(i)) {
      EXPECT_LT(p.id[i - 1], p.id[i]) << "sort not stable";
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::uint32_t c = cl.cell_of(i);
    EXPECT_LE(cl.row_begin(c, 0), i);
    EXPECT_GT(cl.row_end(c, 0), i);
    // the particle lies in (or, if outside the grid, is clamped to) the cell's column/row
    const int cx = static_cast<int>(c) % cl.nx(), cz = static_cast<int>(c) / cl.nx();
    EXPECT_GE(cx, 1); EXPECT_LE(cx, cl.nx() - 2);
    EXPECT_GE(cz, 1); EXPECT_LE(cz, cl.nz() - 2);
    const double gx = kBox.xmin + (cx - 1) * cl.cell(), gz = kBox.zmin + (cz - 1) * cl.cell();
    const bool x_clamped_low = cx == 1, x_clamped_high = cx == cl.nx() - 2;
    const bool z_clamped_low = cz == 1, z_clamped_high = cz == cl.nz() - 2;
    EXPECT_TRUE(x_clamped_low || p.x[i] >= gx - 1e-12) << "x = " << p.x[i];
    EXPECT_TRUE(x_clamped_high || p.x[i] < gx + cl.cell() + 1e-12) << "x = " << p.x[i];
    EXPECT_TRUE(z_clamped_low || p.z[i] >= gz - 1e-12) << "z = " << p.z[i];
    EXPECT_TRUE(z_clamped_high || p.z[i] < gz + cl.cell() + 1e-12) << "z = " << p.z[i];
  }
}

// The sort's parallel parts (cell location, permutations) must give the same stable order on 1,
// 2 and 3 threads (3: uneven shares), and the list stays reusable when the count changes.
TEST(CellList, SameOrderOnOneTwoAndThreeThreads) {
  const int before = omp_get_max_threads();
  std::vector<std::int64_t> reference;
  for (int threads : {1, 2, 3, 1}) {
    SCOPED_TRACE(threads);
    omp_set_num_threads(threads);
    Particles p = random_points(kBox, 3001, 41, 1.0);
    CellList cl = make_list(kBox);
    cl.sort(p);
    cl.sort(p);  // sorting sorted particles keeps them in place
    if (reference.empty()) reference = p.id;
    EXPECT_EQ(p.id, reference);
    for (std::size_t i = 1; i < p.size(); ++i) {
      if (cl.cell_of(i - 1) == cl.cell_of(i)) {
        ASSERT_LT(p.id[i - 1], p.id[i]) << "sort not stable";
      }
    }
    for (std::size_t i = 0; i < p.size(); ++i) ASSERT_EQ(cl.cell_of(i), cl.locate(p.x[i], p.z[i]));
    expect_neighbours_match(cl, p, kBox.cell);
  }
  omp_set_num_threads(before);
}

TEST(CellList, EmptyAndSingleParticle) {
  CellList cl = make_list(kBox);
  Particles p;
  cl.sort(p);
  EXPECT_EQ(p.size(), 0u);
  p.add(0.5, 0.5, 1000.0, 1.0, Kind::fluid);
  cl.sort(p);
  int count = 0;
  cl.for_each_neighbour(p, 0, kBox.cell, [&](std::size_t) { ++count; });
  EXPECT_EQ(count, 0);
}

}  // namespace
