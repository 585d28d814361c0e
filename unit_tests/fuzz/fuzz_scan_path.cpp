// libFuzzer harness: the scan-path CSV reader (boundary/Hotm_ScanPath, "Path File"), then the path queried
// where a laser queries it. The reader reports bad files with std::invalid_argument (its caller adds the list).
#include <stdexcept>

#include "boundary/Hotm_ScanPath.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  hotm::fuzz::init(".csv");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = hotm::fuzz::writeScratch(data, size, ".csv");
  try {
    const hotm::ScanPath p = hotm::ScanPath::readCsv(path, 0.0);
    const double a = p.startTime(), b = p.endTime();
    for (int k = 0; k <= 4; ++k) (void)p.beamAt(a + (b - a) * k / 4);
    (void)p.onTime(a, b);
    (void)p.onCentroid(a, b);
  } catch (const std::invalid_argument&) {
  } catch (const hotm::Error&) {
  } catch (const std::exception& e) {
    hotm::fuzz::internalError(e.what());
  }
  return 0;
}
