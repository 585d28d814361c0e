#pragma once
// Particle size distributions of a powder: a truncated Gaussian, a truncated log-normal, or a measured cumulative
// distribution (diameter, cumulative fraction) read from a CSV file, each given by number or by volume (mass).
// Diameters are drawn by number: a distribution given by volume has the number density f_V(d)/d^3, drawn by
// rejection from f_V with acceptance (d_min/d)^3.
#include <string>
#include <vector>

#include "powder/Hotm_PowderRandom.hpp"

namespace hotm {
struct InputContext;
}

namespace hotm::powder {

enum class SizeBasis { Number, Volume };

class SizeDistribution {
 public:
  enum class Kind { TruncatedGaussian, LogNormal, Measured };

  // mean and standard deviation of the untruncated normal (m), truncated to [dMin, dMax].
  static SizeDistribution truncatedGaussian(double mean, double sd, double dMin, double dMax, SizeBasis basis);
  // ln d normal with mean ln(median) and standard deviation ln(geometricSd), truncated to [dMin, dMax].
  static SizeDistribution logNormal(double median, double geometricSd, double dMin, double dMax, SizeBasis basis);
  // Piecewise-linear cumulative fraction through the points (diameters increasing, fractions from 0 to 1).
  static SizeDistribution measured(std::vector<double> diameters, std::vector<double> cumulative, SizeBasis basis);
  // Reads "diameter_m,cumulative_fraction" rows (a header line and '#' comments allowed); InputError on a file
  // that is missing, malformed or not cumulative, naming ctx's parameter `parameter`.
  static SizeDistribution readCsv(const std::string& path, SizeBasis basis, const InputContext& ctx,
                                  const std::string& parameter);

  Kind kind() const { return kind_; }
  SizeBasis basis() const { return basis_; }
  double minDiameter() const { return dMin_; }
  double maxDiameter() const { return dMax_; }

  // The cumulative fraction as the user gave it (by number or by volume, per basis()).
  double givenCdf(double d) const;
  // The cumulative fraction by number of the diameters sample() draws.
  double numberCdf(double d) const;
  // Mean of d^3 by number (m^3): the mean particle volume is pi/6 times it.
  double meanCubeByNumber() const { return meanCube_; }

  // One diameter (m), distributed by number.
  double sample(PowderRandom& rng) const;

 private:
  SizeDistribution() = default;
  void tabulate();  // the number CDF and the mean cube on a fine grid
  double inverseGiven(double u) const;

  Kind kind_ = Kind::TruncatedGaussian;
  SizeBasis basis_ = SizeBasis::Number;
  double a_ = 0, b_ = 0;  // mean and sd (Gaussian) or ln median and ln gsd (log-normal)
  double dMin_ = 0, dMax_ = 0;
  double cdfLo_ = 0, cdfHi_ = 1;  // untruncated CDF at dMin, dMax
  std::vector<double> pd_, pf_;   // measured points
  std::vector<double> td_, tNumber_;  // table of the number CDF
  double meanCube_ = 0;
};

}  // namespace hotm::powder
