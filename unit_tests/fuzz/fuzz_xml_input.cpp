// libFuzzer harness: the XML input reader (io/Hotm_InputReader: BOM, nesting limit, literals, duplicates) and
// the schema validation of the whole input (core/Hotm_ParameterSchema): the top-level lists, then every module
// sublist against its Type's schema. Modules are not built (that reads their files and meshes).
#include <Teuchos_ParameterList.hpp>

#include "core/Hotm_Registry.hpp"
#include "core/Hotm_Simulation.hpp"
#include "fuzz_common.hpp"
#include "io/Hotm_InputReader.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  hotm::initialize();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string file = "fuzz.xml";
  try {
    Teuchos::RCP<Teuchos::ParameterList> top = hotm::parseInputText(text, file);
    // Plugins are not loaded: their list names libraries to dlopen.
    if (top->isSublist("Plugins")) return 0;
    hotm::Simulation::schema()->validate(*top, hotm::InputContext{file, {"HOTM"}});
    for (const hotm::RegistryBase* r : hotm::RegistryBase::all()) {
      if (!top->isSublist(r->xmlList())) continue;
      Teuchos::ParameterList& list = top->sublist(r->xmlList());
      for (auto it = list.begin(); it != list.end(); ++it) {
        if (!list.entry(it).isList()) continue;
        Teuchos::ParameterList& m = list.sublist(list.name(it));
        if (!m.isType<std::string>("Type")) continue;
        const hotm::InputContext ctx{file, {"HOTM", r->xmlList(), list.name(it)}};
        r->fullSchema(r->find(m.get<std::string>("Type"), ctx)).validate(m, ctx);
      }
    }
  } catch (const hotm::Error&) {
  } catch (const std::exception& e) {
    hotm::fuzz::internalError(e.what());
  }
  return 0;
}
