// Particle storage: structure of arrays, 2D (x, z), double precision.
// Every per-particle field lives here so the cell sort can reorder them together.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace keel {

enum class Kind : std::uint8_t { fluid = 0, wall = 1, body = 2 };

struct Particles {
  // state
  std::vector<double> x, z, vx, vz, rho, p, m;
  std::vector<std::uint8_t> kind;
  std::vector<std::int64_t> id;  // stable across reorders
  // rates from the interaction pass (drho, like the next five, is not kept in order by the cell
  // sort: each step writes it before reading it)
  std::vector<double> ax, az, drho;
  // state at the start of the step (two-stage integrators only; sized by their attach())
  std::vector<double> x0, z0, vx0, vz0, rho0;
  // fields an effect asks for (allocated only when the scene names that effect)
  std::vector<std::vector<double>> fields;

  std::size_t size() const { return x.size(); }

  void add(double px, double pz, double density, double mass, Kind k) {
    x.push_back(px); z.push_back(pz); vx.push_back(0); vz.push_back(0);
    rho.push_back(density); p.push_back(0); m.push_back(mass);
    kind.push_back(static_cast<std::uint8_t>(k));
    id.push_back(static_cast<std::int64_t>(id.size()));
  }

  // Size the rate arrays once, before the run (no allocation in a step).
  void allocate_work() {
    const std::size_t n = size();
    for (auto* v : {&ax, &az, &drho}) v->assign(n, 0.0);
  }

  std::size_t add_field() {
    fields.emplace_back(size(), 0.0);
    return fields.size() - 1;
  }

  std::size_t count(Kind k) const {
    std::size_t c = 0;
    for (auto v : kind) c += (v == static_cast<std::uint8_t>(k));
    return c;
  }
};

}  // namespace keel
