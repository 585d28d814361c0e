#pragma once
// One registry per module kind (Material, Traction, Heat Flux, Geometry, Output), keyed by the XML "Type" string.
// A module registers itself in its own .cpp with one line, HOTM_REGISTER(Base, Class, "Type Name"); the class
// provides `static ParameterSchema schema()` (its valid parameters with docs and units) and a constructor taking
// the validated list. Built-in modules live in the shared library libhotm and register when it is loaded; user
// plugins register when their library is dlopen'ed (core/Hotm_PluginLoader.hpp).
#include <Teuchos_ParameterList.hpp>

#include <cstring>
#include <functional>
#include <map>
#include <type_traits>
#include <memory>
#include <string>
#include <vector>

#include "core/Hotm_Error.hpp"
#include "core/Hotm_InterfaceStamp.hpp"
#include "core/Hotm_ParameterSchema.hpp"

namespace hotm {

struct RegistryEntry {
  std::string type;
  std::function<ParameterSchema()> schema;  // without "Type": the registry adds it
  std::string origin;                       // "built-in" or the plugin library's path
};

// What a module's constructor threw, as an InputError naming ctx: a ParameterError with its parameter, problem
// and allowed values; another exception whose message starts with a quoted parameter of the schema ("'Points'
// has 4 entries") with that parameter and the whole message; any other without a parameter line.
[[noreturn]] void rethrowModuleError(const std::exception& ex, const ParameterSchema& schema, const InputContext& ctx,
                                     const std::string& kind, const std::string& type);

// Kind-independent view of a registry, for --list-types, docs and the plugin loader.
class RegistryBase {
 public:
  virtual ~RegistryBase() = default;
  virtual const std::string& kind() const = 0;          // "Material"
  virtual const std::string& xmlList() const = 0;       // the top-level list whose sublists use it: "Materials"
  virtual std::vector<const RegistryEntry*> entries() const = 0;
  virtual std::size_t size() const = 0;

  // The full schema of a Type: "Type" plus the module's own parameters.
  ParameterSchema fullSchema(const RegistryEntry& e) const;
  std::vector<std::string> typeNames() const;
  const RegistryEntry& find(const std::string& type, const InputContext& ctx) const;

  // All registries, in a fixed order (for --list-types).
  static std::vector<RegistryBase*>& all();
  // Origin stamped on entries added while a plugin library loads ("built-in" otherwise).
  static std::string& currentOrigin();
  // Clashes found while registering (a Type registered twice, another interface stamp); checked by
  // initialize() and the plugin loader.
  static std::vector<std::string>& registrationErrors();
  // The interface stamp libhotm was built with (HOTM_INTERFACE_STAMP of its own build; not inline, so a plugin
  // compares its own against libhotm's).
  static const char* interfaceStamp();
};

template <class Base>
class Registry : public RegistryBase {
 public:
  using Factory = std::function<std::unique_ptr<Base>(const Teuchos::ParameterList&, const InputContext&)>;

  static Registry& instance();  // defined (explicitly instantiated) in libhotm, one per kind

  bool add(const std::string& type, std::function<ParameterSchema()> schema, Factory make,
           const char* stamp = HOTM_INTERFACE_STAMP) {
    // Never throw here: this runs in static initialisers (of libhotm, or inside dlopen of a plugin).
    if (std::strcmp(stamp, interfaceStamp()) != 0) {
      registrationErrors().push_back("the " + kind_ + " Type '" + type + "' was built against another HOTM interface (stamp " +
                                     stamp + "; this HOTM has " + interfaceStamp() + ")");
      return false;
    }
    if (items_.count(type)) {
      registrationErrors().push_back("two modules register the " + kind_ + " Type '" + type + "' (" +
                                     items_.at(type).entry.origin + " and " + currentOrigin() + ")");
      return false;
    }
    items_[type] = Item{RegistryEntry{type, std::move(schema), currentOrigin()}, std::move(make)};
    return true;
  }

  // Validates the user's sublist against the Type's schema (filling defaults) and builds the module.
  std::unique_ptr<Base> create(Teuchos::ParameterList& list, const InputContext& ctx) const {
    if (!list.isParameter("Type"))
      throw InputError(ctx, "Type", "missing required parameter (which " + kind_ + " module to use)",
                       "one of the registered " + kind_ + " Types: " + join(typeNames()));
    if (!list.isType<std::string>("Type"))
      throw InputError(ctx, "Type", "must be a string", "one of " + join(typeNames()));
    const RegistryEntry& e = find(list.get<std::string>("Type"), ctx);
    fullSchema(e).validate(list, ctx);
    try {
      return items_.at(e.type).make(list, ctx);
    } catch (const Error&) {
      throw;
    } catch (const std::exception& ex) {
      rethrowModuleError(ex, fullSchema(e), ctx, kind_, e.type);
    }
  }

  const std::string& kind() const override { return kind_; }
  const std::string& xmlList() const override { return xmlList_; }
  std::size_t size() const override { return items_.size(); }
  std::vector<const RegistryEntry*> entries() const override {
    std::vector<const RegistryEntry*> v;
    for (const auto& kv : items_) v.push_back(&kv.second.entry);
    return v;
  }

 private:
  Registry(std::string kind, std::string xmlList) : kind_(std::move(kind)), xmlList_(std::move(xmlList)) {
    all().push_back(this);
  }
  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", '" : "'") + v[i] + "'";
    return s.empty() ? "(none registered)" : s;
  }
  struct Item {
    RegistryEntry entry;
    Factory make;
  };
  std::string kind_, xmlList_;
  std::map<std::string, Item> items_;
};

// Touches every registry so that all() lists them in a fixed order; called by hotm::initialize().
void createRegistries();

}  // namespace hotm

namespace hotm {
namespace detail {
// Modules may take the input context too (file name, list path): modules that read files resolve relative paths
// against the input file's directory with it (inputDirectory()).
template <class Base, class Class>
std::unique_ptr<Base> construct(const Teuchos::ParameterList& p, const InputContext& ctx) {
  if constexpr (std::is_constructible_v<Class, const Teuchos::ParameterList&, const InputContext&>)
    return std::unique_ptr<Base>(new Class(p, ctx));
  else
    return std::unique_ptr<Base>(new Class(p));
}
}  // namespace detail
}  // namespace hotm

#define HOTM_CAT_IMPL(a, b) a##b
#define HOTM_CAT(a, b) HOTM_CAT_IMPL(a, b)
// Registers Class under TypeName in the registry of Base. Put it at namespace scope in the class's .cpp file.
// It also records, in the library file itself, the interface stamp of the headers it was compiled against: the
// plugin loader reads it before it loads the library (a library built against other headers could crash in its
// static initialisers already) and refuses another stamp.
#define HOTM_REGISTER(Base, Class, TypeName)                                                          \
  namespace {                                                                                         \
  __attribute__((used, section(".hotm_interface"))) const char HOTM_CAT(hotm_interface_stamp_, __LINE__)[] = \
      "HOTM-INTERFACE-STAMP:" HOTM_INTERFACE_STAMP ":";                                              \
  const bool HOTM_CAT(hotm_registered_, __LINE__) = ::hotm::Registry<Base>::instance().add(          \
      TypeName, [] { return Class::schema(); },                                                       \
      &::hotm::detail::construct<Base, Class>, HOTM_INTERFACE_STAMP);                                 \
  }
