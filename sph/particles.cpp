// The field table of the particles; see particles.hpp.
#include "sph/particles.hpp"

namespace keel {

Particles::Particles() {
  using T = FieldInfo::Type;
  const auto member = [this](const char* name, const char* unit, unsigned flags, std::vector<double> Particles::*v) {
    table_.push_back({name, flags, T::f64, v, -1, -1, unit});
  };
  member("x", "m", kSorted | kSnapshot, &Particles::x);
  member("z", "m", kSorted | kSnapshot, &Particles::z);
  member("vx", "m/s", kSorted | kSnapshot, &Particles::vx);
  member("vz", "m/s", kSorted | kSnapshot, &Particles::vz);
  member("rho", "kg/m^3", kSorted | kSnapshot, &Particles::rho);
  member("p", "Pa", kSorted | kSnapshot, &Particles::p);
  member("m", "kg/m", kSorted, &Particles::m);
  table_.push_back({"kind", kSorted | kSnapshot, T::u8, nullptr, -1, -1, "1"});
  table_.push_back({"id", kSorted | kSnapshot, T::i64, nullptr, -1, -1, "1"});
  member("ax", "m/s^2", kSorted, &Particles::ax);  // a body particle's rigid acceleration lives across steps
  member("az", "m/s^2", kSorted, &Particles::az);
  member("drho", "kg/m^3/s", kWork, &Particles::drho);
}

void Particles::allocate_work() {
  const std::size_t n = size();
  for (auto* v : {&ax, &az, &drho}) v->resize(n, 0.0);
  for (auto& f : fields) f.resize(n, 0.0);
}

std::size_t Particles::add_field(const std::string& name, const std::string& unit, unsigned flags) {
  if (find(name)) throw std::logic_error("particle field \"" + name + "\" added twice");
  fields.emplace_back(size(), 0.0);
  table_.push_back({name, flags, FieldInfo::Type::f64, nullptr, static_cast<int>(fields.size() - 1), -1, unit});
  return fields.size() - 1;
}

std::size_t Particles::add_integrated_field(const std::string& name, const std::string& unit) {
  const std::size_t k = add_field(name, unit, kSorted | kIntegrated);
  const std::size_t rate = add_field("d" + name + "/dt", unit + "/s", kWork);
  table_[table_.size() - 2].rate = static_cast<int>(rate);
  return k;
}

const FieldInfo* Particles::find(const std::string& name) const {
  for (const FieldInfo& f : table_)
    if (f.name == name) return &f;
  return nullptr;
}

std::size_t Particles::count(Kind k) const {
  std::size_t c = 0;
  for (auto v : kind) c += (v == static_cast<std::uint8_t>(k));
  return c;
}

}  // namespace keel
