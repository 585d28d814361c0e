#include "analysis/Hotm_CellFraction.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hotm {

double tetFractionBelow(const double t[4], double theta) {
  double v[4] = {t[0], t[1], t[2], t[3]};
  std::sort(v, v + 4);
  const double a = v[0], b = v[1], c = v[2], d = v[3];
  if (theta <= a) return 0.0;
  if (theta >= d) return 1.0;
  if (theta <= b) return (theta - a) * (theta - a) * (theta - a) / ((b - a) * (c - a) * (d - a));
  if (theta >= c) return 1.0 - (d - theta) * (d - theta) * (d - theta) / ((d - a) * (d - b) * (d - c));
  // b < theta < c: the divided difference (P(a) - P(b)) / (b - a) of P(s) = (theta - s)^3 / ((c - s)(d - s)),
  // or -P'(a) where a and b (nearly) coincide.
  const auto P = [&](double s) { return (theta - s) * (theta - s) * (theta - s) / ((c - s) * (d - s)); };
  double F;
  if (b - a > 1e-6 * (d - a)) {
    F = (P(a) - P(b)) / (b - a);
  } else {
    const double u = theta - a, ca = c - a, da = d - a;
    F = 3 * u * u / (ca * da) - u * u * u * (1 / ca + 1 / da) / (ca * da);
  }
  return std::clamp(F, 0.0, 1.0);
}

double tetMeanOf(const double t[4], const std::function<double(double)>& f, double lo, double hi) {
  const double a = std::min({t[0], t[1], t[2], t[3]}), d = std::max({t[0], t[1], t[2], t[3]});
  if (d < lo) return 0.0;
  if (a > hi || (a == d && a >= lo && lo == hi)) return 1.0;
  if (lo == hi) return 1.0 - tetFractionBelow(t, lo);  // a step: the volume at or above it
  if (a == d) return f(a);
  // Breakpoints: the knots and the ends of f's transition, inside (a, d).
  std::vector<double> br = {a, d};
  for (double s : {t[0], t[1], t[2], t[3], lo, hi})
    if (s > a && s < d) br.push_back(s);
  std::sort(br.begin(), br.end());
  const double width = (hi - lo) / 32;
  double mean = 0;
  for (std::size_t i = 0; i + 1 < br.size(); ++i) {
    const double s0 = br[i], s1 = br[i + 1];
    if (s1 <= s0) continue;
    const bool varies = s1 > lo && s0 < hi;
    const int m = varies ? std::min(256, std::max(1, static_cast<int>(std::ceil((s1 - s0) / width)))) : 1;
    double F0 = tetFractionBelow(t, s0);
    for (int k = 1; k <= m; ++k) {
      const double q0 = s0 + (s1 - s0) * (k - 1) / m, q1 = k == m ? s1 : s0 + (s1 - s0) * k / m;
      const double F1 = tetFractionBelow(t, q1);
      mean += f(0.5 * (q0 + q1)) * (F1 - F0);  // midpoint of f against the volume between the two levels
      F0 = F1;
    }
  }
  return mean;
}

}  // namespace hotm
