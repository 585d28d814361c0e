#include "parallel/Hotm_NodalFields.hpp"

#include "core/Hotm_Error.hpp"
#include "parallel/Hotm_Distribution.hpp"

namespace hotm {

NodalFields::NodalFields(const LocalDiscretization& d) : d_(d) {}

void NodalFields::add(const std::string& name, int components, bool output, bool restart) {
  if (fields_.count(name)) throw Error(ExitCode::Internal, "nodal field '" + name + "' registered twice");
  for (const State& s : states_)
    if (s.name == name) throw Error(ExitCode::Internal, "nodal field '" + name + "' is also a registered state");
  Field f;
  f.components = components;
  f.output = output;
  f.restart = restart;
  f.owned = Teuchos::rcp(new mv_t(d_.ownedNodeMap, components, true));
  f.overlap = Teuchos::rcp(new mv_t(d_.overlapNodeMap, components, true));
  fields_[name] = f;
  order_.push_back(name);
}

NodalFields::Field& NodalFields::get(const std::string& name) {
  auto it = fields_.find(name);
  if (it == fields_.end()) throw Error(ExitCode::Internal, "no nodal field '" + name + "'");
  return it->second;
}

int NodalFields::components(const std::string& name) const {
  auto it = fields_.find(name);
  if (it == fields_.end()) throw Error(ExitCode::Internal, "no nodal field '" + name + "'");
  return it->second.components;
}

mv_t& NodalFields::owned(const std::string& name) { return *get(name).owned; }
mv_t& NodalFields::overlap(const std::string& name) { return *get(name).overlap; }

void NodalFields::updateGhosts(const std::string& name) {
  Field& f = get(name);
  f.overlap->doImport(*f.owned, *d_.nodeImporter, Tpetra::INSERT);
}

void NodalFields::rebuildOverlap() {
  for (auto& kv : fields_) {
    Field& f = kv.second;
    f.overlap = Teuchos::rcp(new mv_t(d_.overlapNodeMap, f.components, true));
    f.overlap->doImport(*f.owned, *d_.nodeImporter, Tpetra::INSERT);
  }
}

void NodalFields::sumIntoOwners(const std::string& name) {
  Field& f = get(name);
  f.owned->putScalar(0.0);
  f.owned->doExport(*f.overlap, *d_.nodeImporter, Tpetra::ADD);
}

std::vector<double> NodalFields::ownedInterleaved(const std::string& name) {
  Field& f = get(name);
  const std::size_t n = f.owned->getLocalLength();
  std::vector<double> out(n * static_cast<std::size_t>(f.components));
  auto v = f.owned->getLocalViewHost(Tpetra::Access::ReadOnly);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < f.components; ++c) out[i * f.components + c] = v(i, c);
  return out;
}

std::vector<std::string> NodalFields::outputNames() const {
  std::vector<std::string> v;
  for (const auto& n : order_)
    if (fields_.at(n).output) v.push_back(n);
  return v;
}

std::vector<std::string> NodalFields::restartNames() const {
  std::vector<std::string> v;
  for (const auto& n : order_)
    if (fields_.at(n).restart) v.push_back(n);
  return v;
}

void NodalFields::setOwnedInterleaved(const std::string& name, const std::vector<double>& values) {
  Field& f = get(name);
  const std::size_t n = f.owned->getLocalLength();
  if (values.size() != n * static_cast<std::size_t>(f.components))
    throw Error(ExitCode::Internal, "nodal field '" + name + "': " + std::to_string(values.size()) + " values for " +
                                        std::to_string(n) + " owned nodes");
  {
    auto v = f.owned->getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < f.components; ++c) v(i, c) = values[i * f.components + c];
  }
  f.overlap->doImport(*f.owned, *d_.nodeImporter, Tpetra::INSERT);
}

void NodalFields::addState(State s) {
  if (fields_.count(s.name)) throw Error(ExitCode::Internal, "nodal state '" + s.name + "' is also a field");
  for (const State& o : states_)
    if (o.name == s.name) throw Error(ExitCode::Internal, "nodal state '" + s.name + "' registered twice");
  states_.push_back(std::move(s));
}

}  // namespace hotm
