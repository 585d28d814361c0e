#include "core/Hotm_Registry.hpp"

#include <algorithm>

#include "boundary/Hotm_HeatFlux.hpp"
#include "boundary/Hotm_Traction.hpp"
#include "io/Hotm_Output.hpp"
#include "materials/Hotm_Material.hpp"
#include "materials/Hotm_StressModel.hpp"
#include "mesh/Hotm_GeometrySource.hpp"

namespace hotm {

std::vector<RegistryBase*>& RegistryBase::all() {
  static std::vector<RegistryBase*> v;
  return v;
}

std::string& RegistryBase::currentOrigin() {
  static std::string origin = "built-in";
  return origin;
}

std::vector<std::string>& RegistryBase::registrationErrors() {
  static std::vector<std::string> v;
  return v;
}

const char* RegistryBase::interfaceStamp() { return HOTM_INTERFACE_STAMP; }

std::vector<std::string> RegistryBase::typeNames() const {
  std::vector<std::string> v;
  for (const auto* e : entries()) v.push_back(e->type);
  return v;
}

ParameterSchema RegistryBase::fullSchema(const RegistryEntry& e) const {
  ParameterSchema inner = e.schema();
  ParameterSchema s(inner.description());
  std::vector<std::string> types = typeNames();
  s.addString("Type", "Which " + kind() + " module: '" + e.type + "' here.").isRequired().oneOf(types);
  return ParameterSchema::concatenate(s, inner);
}

const RegistryEntry& RegistryBase::find(const std::string& type, const InputContext& ctx) const {
  for (const auto* e : entries())
    if (e->type == type) return *e;
  std::vector<std::string> names = typeNames();
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) list += (i ? ", '" : "'") + names[i] + "'";
  const std::string hint = closestMatch(type, names);
  throw InputError(ctx, "Type",
                   "unknown " + kind() + " Type '" + type + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"),
                   "one of the registered " + kind() + " Types: " + (list.empty() ? "(none)" : list) +
                       "; a plugin library listed under \"Plugins\" can add more (hotm --list-types shows them)");
}

template <>
Registry<Material>& Registry<Material>::instance() {
  static Registry r("Material", "Materials");
  return r;
}
template <>
Registry<StressModel>& Registry<StressModel>::instance() {
  static Registry r("Stress Model", "Stress Models");
  return r;
}
template <>
Registry<Traction>& Registry<Traction>::instance() {
  static Registry r("Traction", "Tractions");
  return r;
}
template <>
Registry<HeatFlux>& Registry<HeatFlux>::instance() {
  static Registry r("Heat Flux", "Heat Fluxes");
  return r;
}
template <>
Registry<GeometrySource>& Registry<GeometrySource>::instance() {
  static Registry r("Geometry", "Geometry");
  return r;
}
template <>
Registry<Output>& Registry<Output>::instance() {
  static Registry r("Output", "Output");
  return r;
}

void createRegistries() {
  // Order of all(): creation order. Static initialisers of modules may already have created some; make the
  // order fixed by sorting by a rank of kind.
  Registry<GeometrySource>::instance();
  Registry<Material>::instance();
  Registry<StressModel>::instance();
  Registry<Traction>::instance();
  Registry<HeatFlux>::instance();
  Registry<Output>::instance();
  static const std::vector<std::string> order = {"Geometry", "Material", "Stress Model", "Traction", "Heat Flux", "Output"};
  auto& v = RegistryBase::all();
  std::stable_sort(v.begin(), v.end(), [](RegistryBase* a, RegistryBase* b) {
    auto ia = std::find(order.begin(), order.end(), a->kind()), ib = std::find(order.begin(), order.end(), b->kind());
    return ia < ib;
  });
}

void rethrowModuleError(const std::exception& ex, const ParameterSchema& schema, const InputContext& ctx,
                        const std::string& kind, const std::string& type) {
  if (const auto* pe = dynamic_cast<const ParameterError*>(&ex)) {
    const ParamSpec* spec = schema.find(pe->parameter());
    throw InputError(ctx, pe->parameter(), pe->problem(),
                     !pe->allowed().empty() ? pe->allowed() : spec ? spec->allowedText() : std::string());
  }
  const std::string w = ex.what();
  const auto close = w.size() > 1 && w[0] == '\'' ? w.find('\'', 1) : std::string::npos;
  const ParamSpec* spec = close == std::string::npos ? nullptr : schema.find(w.substr(1, close - 1));
  if (spec) throw InputError(ctx, spec->name, w, spec->allowedText());
  throw InputError(ctx, "", "the " + kind + " '" + type + "' rejected its parameters: " + w, "");
}

}  // namespace hotm
