#include "core/Hotm_PointFields.hpp"

#include <algorithm>

#include "core/Hotm_Error.hpp"

namespace hotm {

namespace {
void fill(std::vector<double>& v, const PointFieldSpec& s, std::size_t points) {
  v.resize(points * static_cast<std::size_t>(s.components));
  for (std::size_t p = 0; p < points; ++p)
    for (int c = 0; c < s.components; ++c)
      v[p * s.components + c] = s.initial.empty() ? 0.0 : s.initial[static_cast<std::size_t>(c) % s.initial.size()];
}
}  // namespace

void PointFields::add(const PointFieldSpec& spec) {
  if (spec.components < 1) throw Error(ExitCode::Internal, "point field '" + spec.name + "' with no components");
  auto it = index_.find(spec.name);
  if (it != index_.end()) {
    Field& f = fields_[it->second];
    if (f.spec.components != spec.components)
      throw Error(ExitCode::Plugin, "two modules register the point field '" + spec.name + "' with " +
                                        std::to_string(f.spec.components) + " and " +
                                        std::to_string(spec.components) + " components");
    f.spec.flags |= spec.flags;
    if ((f.spec.flags & kPointKeepOld) && f.before.size() != f.now.size()) f.before = f.now;
    return;
  }
  Field f;
  f.spec = spec;
  fill(f.now, spec, points_);
  if (spec.flags & kPointKeepOld) f.before = f.now;
  index_[spec.name] = fields_.size();
  fields_.push_back(std::move(f));
}

void PointFields::addView(const PointFieldSpec& spec, std::vector<double>* storage) {
  if (has(spec.name)) throw Error(ExitCode::Internal, "point field '" + spec.name + "' registered twice");
  Field f;
  f.spec = spec;
  f.spec.flags &= ~kPointKeepOld;
  f.view = storage;
  index_[spec.name] = fields_.size();
  fields_.push_back(std::move(f));
}

void PointFields::resize(std::size_t points) {
  // New points get the initial value; existing entries are kept.
  for (Field& f : fields_) {
    if (f.view) continue;
    const std::size_t n0 = f.now.size() / f.spec.components;
    std::vector<double> tail;
    fill(tail, f.spec, points > n0 ? points - n0 : 0);
    f.now.resize(std::min(n0, points) * f.spec.components);
    f.now.insert(f.now.end(), tail.begin(), tail.end());
    if (f.spec.flags & kPointKeepOld) {
      f.before.resize(std::min(n0, points) * f.spec.components);
      f.before.insert(f.before.end(), tail.begin(), tail.end());
    }
  }
  points_ = points;
}

PointFields::Field& PointFields::get(const std::string& name) {
  auto it = index_.find(name);
  if (it == index_.end()) throw Error(ExitCode::Internal, "no point field '" + name + "' is registered");
  return fields_[it->second];
}
const PointFields::Field& PointFields::get(const std::string& name) const {
  auto it = index_.find(name);
  if (it == index_.end()) throw Error(ExitCode::Internal, "no point field '" + name + "' is registered");
  return fields_[it->second];
}

double* PointFields::data(const std::string& name) { return get(name).cur().data(); }
const double* PointFields::data(const std::string& name) const { return get(name).cur().data(); }
double* PointFields::old(const std::string& name) {
  Field& f = get(name);
  if (!(f.spec.flags & kPointKeepOld)) throw Error(ExitCode::Internal, "point field '" + name + "' keeps no old copy");
  return f.before.data();
}
const double* PointFields::old(const std::string& name) const {
  const Field& f = get(name);
  if (!(f.spec.flags & kPointKeepOld)) throw Error(ExitCode::Internal, "point field '" + name + "' keeps no old copy");
  return f.before.data();
}
int PointFields::components(const std::string& name) const { return get(name).spec.components; }
const PointFieldSpec& PointFields::spec(const std::string& name) const { return get(name).spec; }

std::vector<std::string> PointFields::names() const {
  std::vector<std::string> v;
  for (const Field& f : fields_) v.push_back(f.spec.name);
  return v;
}
std::vector<std::string> PointFields::names(unsigned withFlags) const {
  std::vector<std::string> v;
  for (const Field& f : fields_)
    if ((f.spec.flags & withFlags) == withFlags) v.push_back(f.spec.name);
  return v;
}

void PointFields::commitStep() {
  for (Field& f : fields_)
    if (f.spec.flags & kPointKeepOld) f.before = f.now;
}
void PointFields::restoreStep() {
  for (Field& f : fields_)
    if (f.spec.flags & kPointKeepOld) f.now = f.before;
}

}  // namespace hotm
