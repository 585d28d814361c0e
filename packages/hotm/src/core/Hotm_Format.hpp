#pragma once
// Numbers in messages and generated files: the shortest general form with the given significant digits
// (ostream's default float format, like printf's %g).
#include <sstream>
#include <string>

namespace hotm {

inline std::string formatNumber(double v, int precision = 6) {
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}

}  // namespace hotm
