#include "core/Hotm_PluginLoader.hpp"

#include <dlfcn.h>
#include <link.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "core/Hotm_Registry.hpp"

namespace hotm {

namespace fs = std::filesystem;

namespace {

const std::string kStampTag = "HOTM-INTERFACE-STAMP:";

// The interface stamps HOTM_REGISTER recorded in a library file (one per registered module; all equal in a
// library built in one go). Empty: not a library built with HOTM_REGISTER.
std::set<std::string> stampsIn(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::set<std::string> out;
  for (std::size_t at = bytes.find(kStampTag); at != std::string::npos; at = bytes.find(kStampTag, at + 1)) {
    const std::size_t b = at + kStampTag.size(), e = bytes.find(':', b);
    // Only a stamp's characters: the loader's own copy of the tag (in libhotm) is followed by other bytes, which a
    // Clang build places so that a ':' follows within 64 bytes.
    if (e == std::string::npos || e == b || e - b > 64) continue;
    const std::string s = bytes.substr(b, e - b);
    if (s.find_first_not_of("0123456789abcdefABCDEF") == std::string::npos) out.insert(s);
  }
  return out;
}

bool isElf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char m[4] = {0, 0, 0, 0};
  in.read(m, 4);
  return in && std::memcmp(m, "\x7f" "ELF", 4) == 0;
}

// Every loaded object whose file is named libhotm.so* (real paths).
std::set<std::string> loadedLibhotms() {
  std::set<std::string> out;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* data) {
        if (info->dlpi_name && *info->dlpi_name) {
          const fs::path p(info->dlpi_name);
          if (p.filename().string().rfind("libhotm.so", 0) == 0) {
            std::error_code ec;
            const fs::path c = fs::canonical(p, ec);
            static_cast<std::set<std::string>*>(data)->insert(ec ? p.string() : c.string());
          }
        }
        return 0;
      },
      &out);
  return out;
}

// The path of the object a handle refers to (for a bare name the dynamic loader found).
std::string pathOf(void* handle) {
  link_map* lm = nullptr;
  if (dlinfo(handle, RTLD_DI_LINKMAP, &lm) != 0 || !lm || !lm->l_name) return std::string();
  std::error_code ec;
  const fs::path c = fs::canonical(lm->l_name, ec);
  return ec ? std::string(lm->l_name) : c.string();
}

// Libraries loaded so far, by real path: a library named twice (twice in the input, or on the command line and in
// the input) is loaded once; the second naming gets the first one's result.
std::map<std::string, LoadedPlugin>& loaded() {
  static std::map<std::string, LoadedPlugin> m;
  return m;
}

}  // namespace

LoadedPlugin loadPlugin(const std::string& name, const std::string& baseDirectory, const InputContext& ctx,
                        const std::string& parameter) {
  std::string path = name;
  const bool hasSlash = name.find('/') != std::string::npos;
  // Absolute, so that dlopen does not search its path for a name the user gave as a file.
  if (hasSlash) path = fs::absolute(fs::path(name).is_relative() ? fs::path(baseDirectory) / name : fs::path(name)).lexically_normal().string();
  if (hasSlash && !fs::exists(path))
    throw InputError(ctx, parameter, "plugin library '" + path + "' does not exist",
                     "a path to a shared library (.so) built against HOTM, absolute or relative to the input file",
                     ExitCode::Plugin);
  const std::string rebuild = "a plugin built against this HOTM's installed headers (find_package(HOTM), interface "
                              "stamp " + std::string(RegistryBase::interfaceStamp()) + "): rebuild it";
  // The stamp is read from the file before it is loaded: a library built against other headers may crash in its
  // static initialisers, or register modules that compute with another layout.
  const auto checkStamps = [&](const std::string& file) {
    const std::set<std::string> stamps = stampsIn(file);
    if (stamps.empty())
      throw InputError(ctx, parameter,
                       "'" + file + "' is not an HOTM plugin: it carries no HOTM interface stamp (HOTM_REGISTER records one)",
                       "a library whose sources use HOTM_REGISTER(...) (docs/writing_a_plugin.md)", ExitCode::Plugin);
    for (const std::string& s : stamps)
      if (s != RegistryBase::interfaceStamp())
        throw InputError(ctx, parameter,
                         "plugin library '" + file + "' was built against another HOTM interface (stamp " + s +
                             "; this HOTM has " + RegistryBase::interfaceStamp() +
                             "): its modules would crash or compute with another data layout",
                         rebuild, ExitCode::Plugin);
  };
  if (hasSlash) {
    std::error_code ec;
    const std::string real = fs::canonical(path, ec).string();
    if (!ec && loaded().count(real)) return loaded().at(real);
    if (isElf(path)) checkStamps(path);  // anything else: dlopen says what it is
  }

  std::map<std::string, std::size_t> before;
  for (const RegistryBase* r : RegistryBase::all()) before[r->kind()] = r->size();
  const std::set<std::string> hotmBefore = loadedLibhotms();

  RegistryBase::currentOrigin() = path;
  RegistryBase::registrationErrors().clear();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  std::string dlError;
  if (!handle) {
    const char* e = dlerror();
    dlError = e ? e : "unknown dlopen error";
  }
  RegistryBase::currentOrigin() = "built-in";
  if (handle) {
    const std::string real = pathOf(handle);
    if (!hasSlash && !real.empty() && loaded().count(real)) return loaded().at(real);
    // A plugin linked against another libhotm brings a second copy: its modules would register in registries
    // this hotm never reads, or clash with the built-in ones.
    for (const std::string& h : loadedLibhotms())
      if (!hotmBefore.count(h) && !hotmBefore.empty())
        throw InputError(ctx, parameter,
                         "loading plugin library '" + path + "' brought a second copy of libhotm into the process (" + h +
                             ", beside " + *hotmBefore.begin() + ")",
                         "a plugin linked against the libhotm of this hotm (the same installation)", ExitCode::Plugin);
    if (!hasSlash && !real.empty()) checkStamps(real);  // found by the dynamic loader: read it now
  }
  if (!RegistryBase::registrationErrors().empty())
    throw InputError(ctx, parameter, "plugin library '" + path + "': " + RegistryBase::registrationErrors().front(),
                     RegistryBase::registrationErrors().front().find("interface") != std::string::npos
                         ? rebuild
                         : "Type names not used by HOTM or another loaded plugin (hotm --list-types)",
                     ExitCode::Plugin);
  if (!handle)
    throw InputError(ctx, parameter, "cannot load plugin library: " + dlError,
                     "a shared library built against this HOTM version (find_package(HOTM)); check the path and "
                     "that its dependencies are found (ldd)",
                     ExitCode::Plugin);

  LoadedPlugin lp;
  lp.path = path;
  for (const RegistryBase* r : RegistryBase::all()) {
    if (r->size() == before[r->kind()]) continue;
    for (const RegistryEntry* e : r->entries())
      if (e->origin == path) lp.types.push_back(r->kind() + ": " + e->type);
  }
  if (lp.types.empty())
    throw InputError(ctx, parameter, "plugin library '" + path + "' loaded but registered no module",
                     "a library whose sources use HOTM_REGISTER(...) (docs/writing_a_plugin.md)", ExitCode::Plugin);
  loaded()[pathOf(handle).empty() ? path : pathOf(handle)] = lp;
  return lp;
}

}  // namespace hotm
