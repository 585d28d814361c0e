#include "core/Hotm_Limits.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>

#include "core/Hotm_Error.hpp"

namespace hotm {

double availableMemoryBytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024.0;
  return double(::sysconf(_SC_PHYS_PAGES)) * double(::sysconf(_SC_PAGESIZE));
}

std::string allocationProblem(const std::string& parameter, double count, double plausible, double bytesEach,
                              const std::string& what) {
  const double bytes = count * bytesEach, avail = availableMemoryBytes();
  if (count <= plausible && bytes <= 0.5 * avail) return "";
  std::ostringstream os;
  os.precision(3);
  os << "'" << parameter << "' = " << numberText(count) << " " << what << " is implausible: at most "
     << numberText(plausible) << " " << what << " are allowed, and these would take " << bytes / 1e9
     << " GB where this machine has " << avail / 1e9 << " GB available";
  return os.str();
}

}  // namespace hotm
