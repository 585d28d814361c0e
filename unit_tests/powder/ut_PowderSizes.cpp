// Size distributions: the diameters drawn follow the requested distribution (Kolmogorov-Smirnov, p > 0.01 with
// 300+ particles) for the truncated Gaussian and the log-normal, by number and by volume, and for a measured CSV;
// the KS test itself rejects a wrong distribution; the CSV reader's checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "powder/Hotm_BedGenerator.hpp"
#include "powder/Hotm_SizeDistribution.hpp"
#include "PowderTestSupport.hpp"

using namespace powder_test;
using hotm::powder::SizeBasis;
using hotm::powder::SizeDistribution;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> bedDiameters(const hotm::powder::ParticleBed& bed) {
  std::vector<double> d;
  for (const auto& p : bed.particles) d.push_back(2 * p.spheres.at(0).radius);
  return d;
}

double truncGaussCdf(double x, double mu, double sd, double a, double b) {
  const double lo = normalCdf((a - mu) / sd), hi = normalCdf((b - mu) / sd);
  return std::min(1.0, std::max(0.0, (normalCdf((x - mu) / sd) - lo) / (hi - lo)));
}

// By volume the number density is f_V(d) / d^3: its CDF by Simpson's rule on 2000 intervals.
std::function<double(double)> numberCdfOfVolumeGaussian(double mu, double sd, double a, double b) {
  const int n = 2000;
  std::vector<double> xs(n + 1), cum(n + 1, 0.0);
  auto f = [&](double x) { return std::exp(-0.5 * std::pow((x - mu) / sd, 2)) / (x * x * x); };
  for (int i = 0; i <= n; ++i) xs[i] = a + (b - a) * i / n;
  for (int i = 1; i <= n; ++i) {
    const double x0 = xs[i - 1], x1 = xs[i], xm = 0.5 * (x0 + x1);
    cum[i] = cum[i - 1] + (x1 - x0) / 6 * (f(x0) + 4 * f(xm) + f(x1));
  }
  for (auto& c : cum) c /= cum.back();
  return [=](double x) {
    if (x <= a) return 0.0;
    if (x >= b) return 1.0;
    const std::size_t i = std::min<std::size_t>(n - 1, std::size_t((x - a) / (b - a) * n));
    const double t = (x - xs[i]) / (xs[i + 1] - xs[i]);
    return cum[i] + t * (cum[i + 1] - cum[i]);
  };
}

}  // namespace

TEST(PowderSizes, TruncatedGaussianByNumberThroughTheGenerator) {
  auto g = baseGenerator(400, 11, 1e-3);
  const auto bed = hotm::powder::generateBed(g, context(), nullptr, nullptr);
  ASSERT_EQ(bed.particles.size(), 400u);
  double D;
  const double p = ksPValue(bedDiameters(bed), [](double x) { return truncGaussCdf(x, 30e-6, 5e-6, 15e-6, 45e-6); }, &D);
  std::printf("[ measured ] truncated Gaussian by number, 400 particles: KS D = %.4f, p = %.3f\n", D, p);
  EXPECT_GT(p, 0.01);
  for (double d : bedDiameters(bed)) EXPECT_TRUE(d >= 15e-6 && d <= 45e-6) << d;
  // The test can fail: the same sizes against a Gaussian whose mean is 2 um off are rejected.
  const double pWrong = ksPValue(bedDiameters(bed), [](double x) { return truncGaussCdf(x, 32e-6, 5e-6, 15e-6, 45e-6); });
  std::printf("[ measured ] against a mean 2 um off: p = %.2e\n", pWrong);
  EXPECT_LT(pWrong, 0.01);
}

TEST(PowderSizes, TruncatedGaussianByVolume) {
  auto g = baseGenerator(400, 12, 1e-3);
  g.sublist("Size Distribution").set("Basis", std::string("Volume"));
  const auto bed = hotm::powder::generateBed(g, context(), nullptr, nullptr);
  const auto cdf = numberCdfOfVolumeGaussian(30e-6, 5e-6, 15e-6, 45e-6);
  double D;
  const double p = ksPValue(bedDiameters(bed), cdf, &D);
  std::printf("[ measured ] truncated Gaussian by volume, 400 particles: KS D = %.4f, p = %.3f\n", D, p);
  EXPECT_GT(p, 0.01);
  // SizeDistribution::numberCdf of a by-volume distribution agrees with the quadrature above.
  const auto dist = SizeDistribution::truncatedGaussian(30e-6, 5e-6, 15e-6, 45e-6, SizeBasis::Volume);
  for (double x = 16e-6; x < 45e-6; x += 2e-6) EXPECT_NEAR(dist.numberCdf(x), cdf(x), 1e-4) << x;
  // By volume, the number distribution leans to the small sizes: against the by-number CDF the sample is rejected.
  const double pNumber = ksPValue(bedDiameters(bed), [](double x) { return truncGaussCdf(x, 30e-6, 5e-6, 15e-6, 45e-6); });
  std::printf("[ measured ] the by-volume sample against the by-number CDF: p = %.2e\n", pNumber);
  EXPECT_LT(pNumber, 0.01);
}

TEST(PowderSizes, LogNormalByNumber) {
  auto g = baseGenerator(400, 13, 1e-3);
  auto& s = g.sublist("Size Distribution");
  s.remove("Mean Diameter");
  s.remove("Standard Deviation");
  s.set("Type", std::string("Log Normal"));
  s.set("Median Diameter", 28e-6);
  s.set("Geometric Standard Deviation", 1.25);
  const auto bed = hotm::powder::generateBed(g, context(), nullptr, nullptr);
  auto cdf = [](double x) {
    const double m = std::log(28e-6), sg = std::log(1.25);
    const double lo = normalCdf((std::log(15e-6) - m) / sg), hi = normalCdf((std::log(45e-6) - m) / sg);
    return std::min(1.0, std::max(0.0, (normalCdf((std::log(x) - m) / sg) - lo) / (hi - lo)));
  };
  double D;
  const double p = ksPValue(bedDiameters(bed), cdf, &D);
  std::printf("[ measured ] log-normal by number, 400 particles: KS D = %.4f, p = %.3f\n", D, p);
  EXPECT_GT(p, 0.01);
}

TEST(PowderSizes, MeasuredCsvByNumber) {
  const std::string path = "/tmp/hotm_ut_psd_" + std::to_string(::getpid()) + ".csv";
  {
    std::ofstream f(path);
    f << "diameter_m,cumulative_fraction\n1.5e-5,0\n2.0e-5,0.1\n2.5e-5,0.3\n3.0e-5,0.55\n3.5e-5,0.8\n4.0e-5,0.95\n4.5e-5,1\n";
  }
  auto g = baseGenerator(500, 14, 1e-3);
  auto& s = g.sublist("Size Distribution");
  for (const char* n : {"Mean Diameter", "Standard Deviation", "Minimum Diameter", "Maximum Diameter"}) s.remove(n);
  s.set("Type", std::string("Measured"));
  s.set("File", path);
  const auto bed = hotm::powder::generateBed(g, context(), nullptr, nullptr);
  const std::vector<double> xd{1.5e-5, 2e-5, 2.5e-5, 3e-5, 3.5e-5, 4e-5, 4.5e-5}, yf{0, 0.1, 0.3, 0.55, 0.8, 0.95, 1};
  auto cdf = [&](double x) {
    if (x <= xd.front()) return 0.0;
    for (std::size_t i = 1; i < xd.size(); ++i)
      if (x <= xd[i]) return yf[i - 1] + (x - xd[i - 1]) / (xd[i] - xd[i - 1]) * (yf[i] - yf[i - 1]);
    return 1.0;
  };
  double D;
  const double p = ksPValue(bedDiameters(bed), cdf, &D);
  std::printf("[ measured ] measured CSV by number, 500 particles: KS D = %.4f, p = %.3f\n", D, p);
  EXPECT_GT(p, 0.01);
  std::remove(path.c_str());
}

TEST(PowderSizes, CsvThatIsNotCumulativeIsRejected) {
  const std::string path = "/tmp/hotm_ut_psd_bad_" + std::to_string(::getpid()) + ".csv";
  {
    std::ofstream f(path);
    f << "1.5e-5,0\n2.5e-5,0.6\n3.5e-5,0.4\n4.5e-5,1\n";
  }
  try {
    SizeDistribution::readCsv(path, SizeBasis::Number, context(), "File");
    FAIL() << "no error";
  } catch (const hotm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3: cumulative fraction 0.4 is below the previous row's 0.6: the file is not cumulative"),
              std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(PowderSizes, MeanCubeMatchesQuadrature) {
  // The mean particle volume the generator uses for its checks: E[d^3] by number against Simpson's rule.
  const auto s = SizeDistribution::truncatedGaussian(30e-6, 5e-6, 15e-6, 45e-6, SizeBasis::Number);
  double num = 0, den = 0;
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const double x = 15e-6 + 30e-6 * i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    const double f = std::exp(-0.5 * std::pow((x - 30e-6) / 5e-6, 2));
    num += w * f * x * x * x, den += w * f;
  }
  EXPECT_NEAR(s.meanCubeByNumber() / (num / den), 1.0, 1e-6);
  (void)kPi;
}
