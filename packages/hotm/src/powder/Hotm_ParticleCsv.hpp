#pragma once
// Reader of the particle CSV (format in Hotm_ParticleBed.hpp): a header line naming the 11 columns in order, then
// one row per sphere. Blank lines and lines starting with '#' are skipped. Every value is checked: numbers finite,
// radius > 0, 0 <= inner radius < radius, the spheres of a particle on consecutive rows numbered 0, 1, 2, ...,
// the same unit quaternion on all of them (norm 1 within 1e-6), no particle id twice.
#include <stdexcept>
#include <string>

#include "core/Hotm_Error.hpp"
#include "powder/Hotm_ParticleBed.hpp"

namespace hotm::powder {

// A problem at a place of the file; what() is the full message (formatFileError form, "particles file error").
class ParticleCsvError : public Error {
 public:
  ParticleCsvError(const std::string& file, long line, int column, const std::string& columnName,
                   const std::string& problem, const std::string& allowed);
  std::string file, columnName, problem, allowed;
  long line;   // 1-based; 0: the file as a whole
  int column;  // 1-based; 0: the row as a whole
  // "line 7, column 6 (radius_m): <problem>"
  std::string where() const;
};

// The column names, in order.
extern const char* const kParticleCsvColumns[11];

// Reads the particles; boxLower/boxUpper/substrateTop of the result are left zero (the CSV does not hold them).
ParticleBed readParticleCsv(const std::string& path);

}  // namespace hotm::powder
