// Serial benchmark of the OTM connectivity kernels: fixed-radius neighbour search (cell grid vs kd-tree) and local
// max-ent shape functions with gradients (cold start, warm start, warm start after a small motion).
//
// Point cloud: a cubic lattice of (n+1)^3 nodes, spacing 1, each node displaced by a uniform random vector in
// [-perturbation, perturbation]^3; every cube is split into 6 tetrahedra (Kuhn/Freudenthal split along the main
// diagonal) and the material points are the tetrahedron barycentres (6 n^3 points; n = 26 gives 105456).
//
// Usage: hotm_bench_lme [--gamma G] [--cells n] [--perturbation P] [--motion M] [--tol0 T] [--seed S]
//                       [--kernel auto|baseline|avx2]
// Times are core-microseconds per material point (thread CPU time, best of 3 repetitions; ranks = 1, no MPI).
#include "discretization/Hotm_LmeShapeFunctions.hpp"
#include "discretization/Hotm_NeighborSearch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <time.h>

namespace {

// Thread CPU time: robust against other processes on the machine, and it is the "core-microseconds" asked for.
double now() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct Options {
  double gamma = 1.8;
  int cells = 26;
  double perturbation = 0.1;
  double motion = 1e-3;
  double tol0 = 1e-6;
  unsigned seed = 12345;
  hotm::LmeKernelVariant kernel = hotm::LmeKernelVariant::Auto;
};

void usage(const char* exe) {
  std::fprintf(stderr,
               "usage: %s [--gamma G (1.8)] [--cells n (26, 6 n^3 material points)] [--perturbation P (0.1)]\n"
               "          [--motion M (1e-3, random displacement before the 2nd warm start, units of h)]\n"
               "          [--tol0 T (1e-6)] [--seed S] [--kernel auto|baseline|avx2 (auto: AVX2 if the CPU has it)]\n",
               exe);
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](double& v) {
      if (i + 1 >= argc) return false;
      char* end = nullptr;
      v = std::strtod(argv[++i], &end);
      return end != nullptr && *end == '\0';
    };
    double v = 0.0;
    if (a == "--gamma" && value(v) && v > 0) o.gamma = v;
    else if (a == "--cells" && value(v) && v >= 1 && v <= 200) o.cells = static_cast<int>(v);
    else if (a == "--perturbation" && value(v) && v >= 0 && v < 0.25) o.perturbation = v;
    else if (a == "--motion" && value(v) && v >= 0) o.motion = v;
    else if (a == "--tol0" && value(v) && v > 0 && v < 1) o.tol0 = v;
    else if (a == "--seed" && value(v)) o.seed = static_cast<unsigned>(v);
    else if (a == "--kernel" && i + 1 < argc) {
      const std::string k = argv[++i];
      if (k == "auto") o.kernel = hotm::LmeKernelVariant::Auto;
      else if (k == "baseline") o.kernel = hotm::LmeKernelVariant::Baseline;
      else if (k == "avx2") o.kernel = hotm::LmeKernelVariant::Avx2;
      else return false;
    }
    else return false;
  }
  return true;
}

struct LmeRun {
  double seconds = 0.0;
  hotm::LmeBatchStatistics stats;
};

// Best of 3 batch evaluations, each starting from lambdaStart; lambda receives the solution.
LmeRun runLme(const hotm::LmeParameters& params, const std::vector<double>& points, const std::vector<double>& h,
              const std::vector<double>& nodes, const hotm::NeighborLists& lists,
              const std::vector<double>& lambdaStart, std::vector<double>& lambda, std::vector<double>& shape,
              std::vector<double>& gradient) {
  LmeRun run;
  run.seconds = 1e300;
  for (int rep = 0; rep < 3; ++rep) {
    lambda = lambdaStart;
    const double t0 = now();
    run.stats = hotm::evaluateLmeBatch(params, h.size(), points.data(), h.data(), nodes.data(), lists.offsets.data(),
                                       lists.indices.data(), lambda.data(), shape.data(), gradient.data());
    run.seconds = std::min(run.seconds, now() - t0);
  }
  return run;
}

void printLme(const char* label, const LmeRun& run, std::size_t numPoints) {
  const auto& s = run.stats;
  std::printf("  %-28s %8.3f us/point   Newton iterations mean %.2f max %d   converged %lld/%lld",
              label, 1e6 * run.seconds / double(numPoints), s.meanIterations(), s.maxIterations,
              static_cast<long long>(s.converged), static_cast<long long>(s.numPoints));
  if (!s.allConverged())
    std::printf("  (not converged %lld, outside hull %lld, too few %lld, singular %lld, invalid %lld)",
                static_cast<long long>(s.notConverged), static_cast<long long>(s.outsideConvexHull),
                static_cast<long long>(s.tooFewNeighbors), static_cast<long long>(s.singularHessian),
                static_cast<long long>(s.invalidInput));
  std::printf("\n");
}

// Worst violation of partition of unity / linear reproduction over all points (a sanity check of the run).
void checkConsistency(const std::vector<double>& points, const std::vector<double>& nodes,
                      const hotm::NeighborLists& lists, const std::vector<double>& shape,
                      const std::vector<double>& gradient, const std::vector<double>& h) {
  double pu = 0.0, lin = 0.0, gsum = 0.0, ident = 0.0;
  for (std::size_t p = 0; p < h.size(); ++p) {
    double s = 0.0, x[3] = {0, 0, 0}, g[3] = {0, 0, 0}, m[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    for (std::int64_t e = lists.offsets[p]; e < lists.offsets[p + 1]; ++e) {
      const double* xa = &nodes[3 * static_cast<std::size_t>(lists.indices[e])];
      s += shape[e];
      for (int i = 0; i < 3; ++i) {
        x[i] += shape[e] * xa[i];
        g[i] += gradient[3 * e + i];
        for (int j = 0; j < 3; ++j) m[3 * i + j] += xa[i] * gradient[3 * e + j];
      }
    }
    pu = std::max(pu, std::abs(s - 1.0));
    for (int i = 0; i < 3; ++i) {
      lin = std::max(lin, std::abs(x[i] - points[3 * p + i]) / h[p]);
      gsum = std::max(gsum, std::abs(g[i]) * h[p]);
      for (int j = 0; j < 3; ++j) ident = std::max(ident, std::abs(m[3 * i + j] - (i == j ? 1.0 : 0.0)));
    }
  }
  std::printf("  consistency (max over points): |sum p - 1| %.1e, |sum p x_a - x|/h %.1e, |sum grad p| h %.1e, "
              "|sum x_a (x) grad p - I| %.1e\n",
              pu, lin, gsum, ident);
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!parse(argc, argv, opt)) {
    usage(argv[0]);
    return 1;
  }
  if (!hotm::selectLmeKernel(opt.kernel)) {
    std::fprintf(stderr, "LME kernel '%s' is not available on this machine\n", hotm::toString(opt.kernel));
    return 1;
  }
  const int n = opt.cells;
  const int nn = n + 1;
  std::mt19937_64 rng(opt.seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);

  // Nodes.
  std::vector<double> nodes(3 * static_cast<std::size_t>(nn) * nn * nn);
  auto nodeId = [nn](int i, int j, int k) { return (static_cast<std::size_t>(k) * nn + j) * nn + i; };
  for (int k = 0; k < nn; ++k)
    for (int j = 0; j < nn; ++j)
      for (int i = 0; i < nn; ++i) {
        const std::size_t a = nodeId(i, j, k);
        nodes[3 * a] = i + opt.perturbation * uniform(rng);
        nodes[3 * a + 1] = j + opt.perturbation * uniform(rng);
        nodes[3 * a + 2] = k + opt.perturbation * uniform(rng);
      }
  // Material points: barycentres of the 6 tetrahedra of each cube (vertex paths 000 -> 111 along the 3! axis orders).
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  const double parity[6] = {1, -1, -1, 1, 1, -1};   // orientation of the unperturbed tetrahedron
  std::vector<double> points;
  points.reserve(3 * 6 * static_cast<std::size_t>(n) * n * n);
  std::size_t inverted = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (int t = 0; t < 6; ++t) {
          const int* perm = perms[t];
          int c[3] = {i, j, k};
          const double* v[4];
          v[0] = &nodes[3 * nodeId(c[0], c[1], c[2])];
          for (int s = 0; s < 3; ++s) {
            ++c[perm[s]];
            v[s + 1] = &nodes[3 * nodeId(c[0], c[1], c[2])];
          }
          double e[3][3];
          for (int s = 0; s < 3; ++s)
            for (int d = 0; d < 3; ++d) e[s][d] = v[s + 1][d] - v[0][d];
          const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                             e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                             e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
          if (det * parity[t] <= 0.0) ++inverted;
          for (int d = 0; d < 3; ++d) points.push_back(0.25 * (v[0][d] + v[1][d] + v[2][d] + v[3][d]));
        }
  const std::size_t numPoints = points.size() / 3, numNodes = nodes.size() / 3;

  hotm::LmeParameters params;
  params.gamma = opt.gamma;
  params.supportTolerance = opt.tol0;

  std::printf("HOTM LME benchmark (serial)\n");
  std::printf("  ranks=1  LME kernel: %s (%d SIMD lanes; AVX2 kernel available: %s)\n",
              hotm::toString(hotm::selectedLmeKernel()), hotm::lmeVectorLanes(),
              hotm::lmeKernelAvailable(hotm::LmeKernelVariant::Avx2) ? "yes" : "no");
  std::printf("  nodes=%zu  material points=%zu (%d^3 cubes x 6 tets, perturbation %.3g h, inverted tets %zu)\n",
              numNodes, numPoints, n, opt.perturbation, inverted);
  std::printf("  gamma=%.3g  Tol0=%.1e  Newton tolerance=%.1e\n", params.gamma, params.supportTolerance,
              params.newtonTolerance);

  // Spacing and cut-off radii.
  std::vector<double> h(numPoints), radii(numPoints);
  double t0 = now();
  hotm::computeLmeSpacing(points.data(), numPoints, nodes.data(), numNodes, h.data());
  const double tSpacing = now() - t0;
  double hMin = 1e300, hMax = 0.0, hMean = 0.0;
  for (std::size_t p = 0; p < numPoints; ++p) {
    radii[p] = hotm::cutoffRadius(h[p], params);
    hMin = std::min(hMin, h[p]);
    hMax = std::max(hMax, h[p]);
    hMean += h[p] / double(numPoints);
  }
  std::printf("  spacing h (kNode=6, kPoint=4): mean %.4f min %.4f max %.4f; cut-off radius mean %.4f; %.3f us/point\n",
              hMean, hMin, hMax, hotm::cutoffRadius(hMean, params), 1e6 * tSpacing / double(numPoints));

  // Neighbour search (build + query), best of 3.
  hotm::NeighborLists grid, kd;
  double tGrid = 1e300, tKd = 1e300;
  for (int rep = 0; rep < 3; ++rep) {
    t0 = now();
    hotm::findNeighborsWithinRadius(hotm::NeighborSearchMethod::CellGrid, points.data(), numPoints, radii.data(),
                                    nodes.data(), numNodes, grid);
    tGrid = std::min(tGrid, now() - t0);
    t0 = now();
    hotm::findNeighborsWithinRadius(hotm::NeighborSearchMethod::KdTree, points.data(), numPoints, radii.data(),
                                    nodes.data(), numNodes, kd);
    tKd = std::min(tKd, now() - t0);
  }
  const bool same = grid.offsets == kd.offsets && grid.indices == kd.indices;
  const double meanNeighbors = double(grid.indices.size()) / double(numPoints);
  std::int64_t maxNeighbors = 0, minNeighbors = 1 << 30;
  for (std::size_t p = 0; p < numPoints; ++p) {
    maxNeighbors = std::max(maxNeighbors, grid.count(p));
    minNeighbors = std::min(minNeighbors, grid.count(p));
  }
  std::printf("Neighbour search (build + query, best of 3)\n");
  std::printf("  cell grid   %8.3f us/point\n", 1e6 * tGrid / double(numPoints));
  std::printf("  kd-tree     %8.3f us/point   (nanoflann, leaf 16)   identical lists: %s\n",
              1e6 * tKd / double(numPoints), same ? "yes" : "NO");
  std::printf("  neighbours per point: mean %.2f min %lld max %lld (total %zu)\n", meanNeighbors,
              static_cast<long long>(minNeighbors), static_cast<long long>(maxNeighbors), grid.indices.size());

  // LME: cold start, warm start at the same configuration, warm start after a small random motion.
  const std::vector<double> zero(3 * numPoints, 0.0);
  std::vector<double> lambda(3 * numPoints), lambdaCold, shape(grid.indices.size()), gradient(3 * grid.indices.size());
  std::printf("LME shape functions + gradients (core-us per material point, best of 3)\n");
  const LmeRun cold = runLme(params, points, h, nodes, grid, zero, lambda, shape, gradient);
  printLme("cold start (lambda = 0)", cold, numPoints);
  checkConsistency(points, nodes, grid, shape, gradient, h);
  lambdaCold = lambda;
  const LmeRun warm = runLme(params, points, h, nodes, grid, lambdaCold, lambda, shape, gradient);
  printLme("warm start, same positions", warm, numPoints);

  // Small motion: every node and material point moves by a random vector of size <= motion * h (a
  // conservative stand-in for one explicit OTM step, whose relative motion is smooth and smaller).
  for (double& c : nodes) c += opt.motion * uniform(rng);
  for (double& c : points) c += opt.motion * uniform(rng);
  hotm::findNeighborsWithinRadius(hotm::NeighborSearchMethod::CellGrid, points.data(), numPoints, radii.data(),
                                  nodes.data(), numNodes, grid);
  shape.resize(grid.indices.size());
  gradient.resize(3 * grid.indices.size());
  char label[64];
  std::snprintf(label, sizeof label, "warm start, moved %.0e h", opt.motion);
  const LmeRun moved = runLme(params, points, h, nodes, grid, lambdaCold, lambda, shape, gradient);
  printLme(label, moved, numPoints);
  checkConsistency(points, nodes, grid, shape, gradient, h);
  const LmeRun movedCold = runLme(params, points, h, nodes, grid, zero, lambda, shape, gradient);
  printLme("same, cold start", movedCold, numPoints);
  return cold.stats.allConverged() && moved.stats.allConverged() && same ? 0 : 2;
}
