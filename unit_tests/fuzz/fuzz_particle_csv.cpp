// libFuzzer harness: the particle CSV reader of the powder bed (powder/Hotm_ParticleCsv).
#include "fuzz_common.hpp"
#include "powder/Hotm_ParticleCsv.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  hotm::fuzz::init(".csv");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = hotm::fuzz::writeScratch(data, size, ".csv");
  try {
    hotm::powder::ParticleBed bed = hotm::powder::readParticleCsv(path);
    (void)bed;
  } catch (const hotm::Error&) {
  } catch (const std::exception& e) {
    hotm::fuzz::internalError(e.what());
  }
  return 0;
}
