#include "powder/Hotm_SizeDistribution.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/Hotm_Error.hpp"

namespace hotm::powder {
namespace {

double normalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

}  // namespace

SizeDistribution SizeDistribution::truncatedGaussian(double mean, double sd, double dMin, double dMax, SizeBasis basis) {
  SizeDistribution s;
  s.kind_ = Kind::TruncatedGaussian;
  s.basis_ = basis;
  s.a_ = mean, s.b_ = sd, s.dMin_ = dMin, s.dMax_ = dMax;
  s.cdfLo_ = normalCdf((dMin - mean) / sd);
  s.cdfHi_ = normalCdf((dMax - mean) / sd);
  s.tabulate();
  return s;
}

SizeDistribution SizeDistribution::logNormal(double median, double geometricSd, double dMin, double dMax,
                                             SizeBasis basis) {
  SizeDistribution s;
  s.kind_ = Kind::LogNormal;
  s.basis_ = basis;
  s.a_ = std::log(median), s.b_ = std::log(geometricSd), s.dMin_ = dMin, s.dMax_ = dMax;
  s.cdfLo_ = normalCdf((std::log(dMin) - s.a_) / s.b_);
  s.cdfHi_ = normalCdf((std::log(dMax) - s.a_) / s.b_);
  s.tabulate();
  return s;
}

SizeDistribution SizeDistribution::measured(std::vector<double> diameters, std::vector<double> cumulative,
                                            SizeBasis basis) {
  SizeDistribution s;
  s.kind_ = Kind::Measured;
  s.basis_ = basis;
  s.pd_ = std::move(diameters);
  s.pf_ = std::move(cumulative);
  s.dMin_ = s.pd_.front();
  s.dMax_ = s.pd_.back();
  s.tabulate();
  return s;
}

SizeDistribution SizeDistribution::readCsv(const std::string& path, SizeBasis basis, const InputContext& ctx,
                                           const std::string& parameter) {
  const std::string allowed = "a CSV file of rows 'diameter_m,cumulative_fraction' (a header line allowed), diameters "
                              "increasing (m), cumulative fractions non-decreasing from 0 to 1 (-)";
  std::ifstream in(path);
  if (!in) throw InputError(ctx, parameter, "'" + path + "' cannot be read: cannot open the file (it does not exist or is not readable)", allowed);
  std::vector<double> d, f;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream is(line);
    double x, y;
    std::string rest;
    if (!(is >> x >> y) || (is >> rest)) {
      if (d.empty() && std::isalpha(static_cast<unsigned char>(line[first]))) continue;  // a header line
      throw InputError(ctx, parameter, "'" + path + "' line " + std::to_string(lineNo) + " is not two numbers 'diameter_m,cumulative_fraction'", allowed);
    }
    const std::string where = "'" + path + "' line " + std::to_string(lineNo) + ": ";
    if (!(x > 0) || !std::isfinite(x)) throw InputError(ctx, parameter, where + "diameter " + numberText(x) + " m is not positive", allowed);
    if (!(y >= 0 && y <= 1)) throw InputError(ctx, parameter, where + "cumulative fraction " + numberText(y) + " is outside [0, 1]", allowed);
    if (!d.empty() && !(x > d.back()))
      throw InputError(ctx, parameter, where + "diameter " + numberText(x) + " m is not larger than the previous row's " + numberText(d.back()) + " m", allowed);
    if (!f.empty() && y < f.back())
      throw InputError(ctx, parameter, where + "cumulative fraction " + numberText(y) + " is below the previous row's " +
                       numberText(f.back()) + ": the file is not cumulative", allowed);
    d.push_back(x);
    f.push_back(y);
  }
  if (d.size() < 2) throw InputError(ctx, parameter, "'" + path + "' has " + std::to_string(d.size()) + " data rows, fewer than 2", allowed);
  if (f.front() != 0.0 || std::abs(f.back() - 1.0) > 1e-9)
    throw InputError(ctx, parameter, "'" + path + "' runs from cumulative fraction " + numberText(f.front()) + " to " +
                     numberText(f.back()) + ", not from 0 to 1", allowed);
  f.back() = 1.0;
  return measured(std::move(d), std::move(f), basis);
}

double SizeDistribution::givenCdf(double d) const {
  if (d <= dMin_) return 0.0;
  if (d >= dMax_) return 1.0;
  switch (kind_) {
    case Kind::TruncatedGaussian: return (normalCdf((d - a_) / b_) - cdfLo_) / (cdfHi_ - cdfLo_);
    case Kind::LogNormal: return (normalCdf((std::log(d) - a_) / b_) - cdfLo_) / (cdfHi_ - cdfLo_);
    case Kind::Measured: {
      const auto it = std::upper_bound(pd_.begin(), pd_.end(), d);
      const std::size_t k = std::size_t(it - pd_.begin());  // pd_[k-1] <= d < pd_[k]
      const double t = (d - pd_[k - 1]) / (pd_[k] - pd_[k - 1]);
      return pf_[k - 1] + t * (pf_[k] - pf_[k - 1]);
    }
  }
  return 0.0;
}

double SizeDistribution::inverseGiven(double u) const {
  double lo = dMin_, hi = dMax_;
  for (int it = 0; it < 64; ++it) {
    const double mid = 0.5 * (lo + hi);
    (givenCdf(mid) < u ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double SizeDistribution::sample(PowderRandom& rng) const {
  if (basis_ == SizeBasis::Number) return inverseGiven(rng.open01());
  for (;;) {  // by volume: number density f_V(d)/d^3, by rejection
    const double d = inverseGiven(rng.open01());
    const double accept = std::pow(dMin_ / d, 3);
    if (rng.uniform() < accept) return d;
  }
}

void SizeDistribution::tabulate() {
  // The given CDF is piecewise linear between table points (density constant per interval); by volume the number
  // weight of an interval is its density times the integral of d^-3 over it.
  const int n = 4000;
  td_.resize(n + 1);
  tNumber_.assign(n + 1, 0.0);
  for (int i = 0; i <= n; ++i) td_[i] = dMin_ + (dMax_ - dMin_) * i / n;
  if (kind_ == Kind::Measured) {  // keep the measured points exactly on the grid
    std::vector<double> g(td_);
    g.insert(g.end(), pd_.begin(), pd_.end());
    std::sort(g.begin(), g.end());
    g.erase(std::unique(g.begin(), g.end()), g.end());
    td_ = g;
    tNumber_.assign(td_.size(), 0.0);
  }
  double cube = 0;
  for (std::size_t i = 1; i < td_.size(); ++i) {
    const double x0 = td_[i - 1], x1 = td_[i];
    const double dF = givenCdf(x1) - givenCdf(x0);
    double w;
    if (basis_ == SizeBasis::Number) {
      w = dF;
      cube += dF * (std::pow(x1, 4) - std::pow(x0, 4)) / (4 * (x1 - x0));
    } else {
      const double density = dF / (x1 - x0);
      w = density * 0.5 * (1 / (x0 * x0) - 1 / (x1 * x1));
      cube += density * (x1 - x0);  // d^3 * f_V/d^3
    }
    tNumber_[i] = tNumber_[i - 1] + w;
  }
  const double total = tNumber_.back();
  for (auto& v : tNumber_) v /= total;
  meanCube_ = basis_ == SizeBasis::Number ? cube : cube / total;
}

double SizeDistribution::numberCdf(double d) const {
  if (basis_ == SizeBasis::Number) return givenCdf(d);
  if (d <= dMin_) return 0.0;
  if (d >= dMax_) return 1.0;
  const auto it = std::upper_bound(td_.begin(), td_.end(), d);
  const std::size_t k = std::size_t(it - td_.begin());
  // Inside an interval the number CDF follows the integral of d^-3 (constant given density).
  const double x0 = td_[k - 1], x1 = td_[k];
  const double frac = (1 / (x0 * x0) - 1 / (d * d)) / (1 / (x0 * x0) - 1 / (x1 * x1));
  return tNumber_[k - 1] + frac * (tNumber_[k] - tNumber_[k - 1]);
}

}  // namespace hotm::powder
