#pragma once
// Shared by the powder tests: a generator list builder and the Kolmogorov-Smirnov p-value.
#include <Teuchos_Array.hpp>
#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/Hotm_Error.hpp"

namespace powder_test {

inline Teuchos::Array<double> arr(std::initializer_list<double> v) { return Teuchos::Array<double>(v.begin(), v.end()); }

inline hotm::InputContext context() {
  hotm::InputContext ctx;
  ctx.file = "/tmp/powder_test_input.xml";
  ctx.path = {"HOTM Powder", "Generator"};
  return ctx;
}

// A Gaussian 30 +- 5 um bed truncated to 15-45 um in a 200 x 200 um box (400 um tall by default), DEM off.
inline Teuchos::ParameterList baseGenerator(int n = 300, int seed = 7, double height = 4e-4) {
  Teuchos::ParameterList g("Generator");
  g.set("Number of Particles", n);
  g.set("Seed", seed);
  g.set("Box Lower", arr({0, 0, 0}));
  g.set("Box Upper", arr({2e-4, 2e-4, height}));
  g.set("Material Density", 4430.0);
  auto& s = g.sublist("Size Distribution");
  s.set("Type", std::string("Truncated Gaussian"));
  s.set("Mean Diameter", 30e-6);
  s.set("Standard Deviation", 5e-6);
  s.set("Minimum Diameter", 15e-6);
  s.set("Maximum Diameter", 45e-6);
  g.sublist("Compaction").set("Enabled", false);
  return g;
}

// Two-sided one-sample Kolmogorov-Smirnov test: the p-value of the largest CDF distance of the sample, from the
// asymptotic Kolmogorov distribution with Stephens' small-sample correction.
inline double ksPValue(std::vector<double> x, const std::function<double(double)>& cdf, double* dOut = nullptr) {
  std::sort(x.begin(), x.end());
  const double n = double(x.size());
  double d = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = cdf(x[i]);
    d = std::max({d, (double(i) + 1) / n - f, f - double(i) / n});
  }
  if (dOut) *dOut = d;
  const double lambda = (std::sqrt(n) + 0.12 + 0.11 / std::sqrt(n)) * d;
  double q = 0;
  for (int k = 1; k <= 200; ++k) q += 2 * ((k % 2) ? 1.0 : -1.0) * std::exp(-2.0 * k * k * lambda * lambda);
  return std::min(1.0, std::max(0.0, q));
}

inline double normalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

}  // namespace powder_test
