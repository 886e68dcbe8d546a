// Particle storage: structure of arrays, 2D (x, z), double precision, and the table of its
// named fields. The state every pass reads (x, z, vx, vz, rho, p, m, kind, id) and the rates
// (ax, az, drho) are members, for plain loops; an effect adds its own fields by name. The cell
// sort, the snapshot writer and the integrators iterate the table by flag, so a new field needs
// no edit there.
#pragma once
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace keel {

// image_fluid, image_wall: periodic images, present only during a step (sph/boundary/periodic.hpp)
enum class Kind : std::uint8_t { fluid = 0, wall = 1, body = 2, image_fluid = 3, image_wall = 4 };

// What the step does with a field.
enum FieldFlag : unsigned {
  kSorted = 1u << 0,    // reordered by the cell sort (state that lives across steps)
  kSnapshot = 1u << 1,  // written to snapshots by default (any field can be asked for by name)
  kIntegrated = 1u << 2,  // advanced in time by the integrator from its rate field (FieldInfo::rate)
  kWork = 0,            // scratch rewritten before it is read in every step: sized, never sorted
};

struct Particles;

struct FieldInfo {
  enum class Type { f64, u8, i64 };
  std::string name;
  unsigned flags = 0;
  Type type = Type::f64;
  std::vector<double> Particles::*member = nullptr;  // a member field, or
  int extra = -1;                                     // the index of an added field in `fields`
  int rate = -1;  // kIntegrated: the index in `fields` of its time derivative (a work field)
  std::string unit;  // SI, per metre of depth where it applies (kg/m, N/m): written with it
};

struct Particles {
  // state
  std::vector<double> x, z, vx, vz, rho, p, m;
  std::vector<std::uint8_t> kind;
  std::vector<std::int64_t> id;  // stable across reorders
  // rates from the interaction pass; ax, az also hold a body particle's rigid acceleration
  std::vector<double> ax, az, drho;
  // fields an effect adds (allocated only when the scene names that effect), by table entry
  std::vector<std::vector<double>> fields;

  Particles();
  std::size_t size() const { return x.size(); }

  void add(double px, double pz, double density, double mass, Kind k) {
    x.push_back(px); z.push_back(pz); vx.push_back(0); vz.push_back(0);
    rho.push_back(density); p.push_back(0); m.push_back(mass);
    kind.push_back(static_cast<std::uint8_t>(k));
    id.push_back(static_cast<std::int64_t>(id.size()));
  }

  // Size the rate arrays and every added field to the particle count (no allocation in a step).
  void allocate_work();

  // A new field of size(), zero, in `unit`; returns its index in `fields`. Names are unique.
  std::size_t add_field(const std::string& name, const std::string& unit, unsigned flags = kSorted);
  // A field the integrators advance for fluid particles, with its rate field "d<name>/dt" (in
  // unit/s) that a pass fills in each rate evaluation (e.g. a stress tensor's components).
  std::size_t add_integrated_field(const std::string& name, const std::string& unit);
  // the table entry of `name`, or null
  const FieldInfo* find(const std::string& name) const;
  const std::vector<FieldInfo>& table() const { return table_; }
  std::size_t count(Kind k) const;

  // f(info, vector&) for every field whose flags contain all of `mask`; the vector is a
  // std::vector of double, std::uint8_t or std::int64_t.
  template <class F>
  void for_each_field(unsigned mask, F&& f) {
    for (const FieldInfo& info : table_)
      if ((info.flags & mask) == mask) visit(*this, info, f);
  }
  template <class F>
  void for_each_field(unsigned mask, F&& f) const {
    for (const FieldInfo& info : table_)
      if ((info.flags & mask) == mask) visit(*this, info, f);
  }

 private:
  template <class Self, class F>
  static void visit(Self& self, const FieldInfo& info, F& f) {
    if (info.type == FieldInfo::Type::u8) f(info, self.kind);
    else if (info.type == FieldInfo::Type::i64) f(info, self.id);
    else f(info, info.member ? self.*info.member : self.fields[static_cast<std::size_t>(info.extra)]);
  }
  std::vector<FieldInfo> table_;
};

}  // namespace keel
