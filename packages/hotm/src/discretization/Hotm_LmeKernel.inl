// The LME kernel (one material point: gather, Newton, shape functions and gradients), compiled twice:
//   Hotm_LmeShapeFunctions.cpp   for the project's target (SSE2, 2 lanes, at the default x86-64),
//   Hotm_LmeKernelAvx2.cpp       under #pragma GCC target("avx2,fma") (4 lanes, fused multiply-add),
// and chosen once at run time (Hotm_LmeKernel.hpp). Not a header: it is included exactly once by each of those
// files, inside namespace hotm::HOTM_LME_KERNEL_NS, after every header it needs (Eigen, <cmath>, <cstring>,
// <algorithm>, <limits>, <immintrin.h>): code defined after the target pragma is compiled for AVX2, and a
// template or inline function of a header instantiated there would be emitted as a weak symbol that the linker
// might also pick for the baseline code. Defined before the pragma, they keep the baseline target. Everything
// below has internal linkage except the two entry points at the end.
//
// HOTM_LME_KERNEL_AVX2 selects the AVX2+FMA variant (the target pragma does not define __AVX2__ in C++).
#if !defined(HOTM_LME_KERNEL_NS)
#error "Hotm_LmeKernel.inl: define HOTM_LME_KERNEL_NS before including"
#endif

namespace {

// ---------------------------------------------------------------------------------------------------------------
// Minimal SIMD layer. GCC/Clang vector extensions compile to SSE2 (2 lanes) at the default x86-64 target and to
// AVX (4 lanes) when the project is built for it; other compilers get a 1-lane fallback with the same code.
// Vector extensions are used instead of auto-vectorisation because, without -ffast-math, compilers neither
// vectorise std::exp nor floating-point reductions.
#if defined(HOTM_LME_KERNEL_AVX2) || (defined(__GNUC__) && defined(__AVX__))
#define HOTM_LME_VEC256 1
#endif
#if defined(HOTM_LME_KERNEL_AVX2) || (defined(__GNUC__) && defined(__FMA__))
#define HOTM_LME_FMA 1
#endif
#if defined(__GNUC__)
#if defined(HOTM_LME_VEC256)
constexpr int kLanes = 4;
#else
constexpr int kLanes = 2;
#endif
typedef double VecD __attribute__((vector_size(8 * kLanes)));
typedef std::uint64_t VecU __attribute__((vector_size(8 * kLanes)));
inline VecU lessMask(VecD a, VecD b) { return (VecU)(a < b); }
#else
constexpr int kLanes = 1;
using VecD = double;
using VecU = std::uint64_t;
inline VecU lessMask(double a, double b) { return a < b ? ~VecU{0} : VecU{0}; }
#endif

constexpr int kPad = 4;              // buffers are padded to a multiple of every lane count used above
constexpr double kMasked = -1e300;   // exponent of a dropped node: its weight is exactly 0

inline VecD load(const double* p) {
  VecD v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, const VecD& v) { std::memcpy(p, &v, sizeof v); }
inline VecD splat(double x) { return VecD{} + x; }
inline VecU toBits(const VecD& v) {
  VecU u;
  std::memcpy(&u, &v, sizeof v);
  return u;
}
inline VecD fromBits(const VecU& u) {
  VecD v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}
inline VecD select(const VecU& mask, const VecD& a, const VecD& b) {
  return fromBits((toBits(a) & mask) | (toBits(b) & ~mask));
}
// max(a, b); explicit on x86 because compilers lower the equivalent select to 4 instructions in some contexts.
#if defined(__GNUC__) && defined(HOTM_LME_VEC256)
inline VecD maximum(const VecD& a, const VecD& b) { return (VecD)_mm256_max_pd((__m256d)a, (__m256d)b); }
#elif defined(__GNUC__) && defined(__SSE2__)
inline VecD maximum(const VecD& a, const VecD& b) { return (VecD)_mm_max_pd((__m128d)a, (__m128d)b); }
#else
inline VecD maximum(const VecD& a, const VecD& b) { return a > b ? a : b; }
#endif
// a * b + c, fused (one rounding) in the FMA variant. The project builds with -std=c++17, where GCC does not
// contract a * b + c by itself (-ffp-contract=off), so the FMA variant says so explicitly.
#if defined(__GNUC__) && defined(HOTM_LME_FMA)
inline VecD madd(const VecD& a, const VecD& b, const VecD& c) {
  return (VecD)_mm256_fmadd_pd((__m256d)a, (__m256d)b, (__m256d)c);
}
#else
inline VecD madd(const VecD& a, const VecD& b, const VecD& c) { return a * b + c; }
#endif
inline VecD madd(double a, const VecD& b, const VecD& c) { return madd(splat(a), b, c); }
inline VecD madd(const VecD& a, double b, const VecD& c) { return madd(a, splat(b), c); }
inline VecD madd(const VecD& a, const VecD& b, double c) { return madd(a, b, splat(c)); }

inline double horizontalSum(const VecD& v) {
  double lanes[kLanes];
  std::memcpy(lanes, &v, sizeof v);
  double s = 0.0;
  for (int l = 0; l < kLanes; ++l) s += lanes[l];
  return s;
}

// Stores kLanes 3-vectors given as x, y, z packets as x0 y0 z0 x1 y1 z1 ...
inline void storeInterleaved(double* out, const VecD& x, const VecD& y, const VecD& z) {
#if defined(__GNUC__) && defined(HOTM_LME_VEC256)
  const __m256d vx = (__m256d)x, vy = (__m256d)y, vz = (__m256d)z;
  const __m256d xy = _mm256_unpacklo_pd(vx, vy);         // x0 y0 x2 y2
  const __m256d zx = _mm256_shuffle_pd(vz, vx, 0b1010);  // z0 x1 z2 x3
  const __m256d yz = _mm256_unpackhi_pd(vy, vz);         // y1 z1 y3 z3
  _mm256_storeu_pd(out, _mm256_permute2f128_pd(xy, zx, 0x20));      // x0 y0 z0 x1
  _mm256_storeu_pd(out + 4, _mm256_blend_pd(yz, xy, 0b1100));       // y1 z1 x2 y2
  _mm256_storeu_pd(out + 8, _mm256_permute2f128_pd(zx, yz, 0x31));  // z2 x3 y3 z3
#elif defined(__GNUC__) && defined(__SSE2__)
  const __m128d vx = (__m128d)x, vy = (__m128d)y, vz = (__m128d)z;
  _mm_storeu_pd(out, _mm_unpacklo_pd(vx, vy));       // x0 y0
  _mm_storeu_pd(out + 2, _mm_shuffle_pd(vz, vx, 2));  // z0 x1
  _mm_storeu_pd(out + 4, _mm_unpackhi_pd(vy, vz));   // y1 z1
#else
  double lx[kLanes], ly[kLanes], lz[kLanes];
  std::memcpy(lx, &x, sizeof x);
  std::memcpy(ly, &y, sizeof y);
  std::memcpy(lz, &z, sizeof z);
  for (int l = 0; l < kLanes; ++l) {
    out[3 * l] = lx[l];
    out[3 * l + 1] = ly[l];
    out[3 * l + 2] = lz[l];
  }
#endif
}

// exp(x) for x <= 709, relative error below 7e-16 (6.4e-16 measured against std::exp by a unit test), exactly 0
// for x < -708 (no overflow guard: callers bound x).
// x = n ln2 + r with |r| <= ln2/2 (round-to-nearest n by the 1.5*2^52 trick, whose low mantissa bits then hold n;
// Cody-Waite two-part ln2), exp(r) by a degree-10 polynomial evaluated with Estrin's scheme (independent
// products for instruction-level parallelism), 2^n added into the exponent bits. The coefficients are the
// degree-10 Chebyshev fit of exp on [-ln2/2, ln2/2] (mpmath.chebyfit; max relative error 2.9e-16), which is as
// accurate as the degree-12 Taylor polynomial.
inline VecD expOf(VecD x) {
  const VecU under = lessMask(x, splat(-708.0));
  x = maximum(x, splat(-708.0));
  const double shifter = 6755399441055744.0;   // 1.5 * 2^52
  const VecD k = madd(x, 1.4426950408889634, splat(shifter));
  const VecD n = k - shifter;
  const VecD r = madd(n, -1.90821492927058770002e-10, madd(n, -6.93147180369123816490e-01, x));
  const VecD r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const VecD p01 = madd(r, 1.0000000000000067423, splat(1.0)),
             p23 = madd(r, 0.16666666666554404471, splat(0.50000000000000056169)),
             p45 = madd(r, 0.0083333333856677824706, splat(0.041666666666573142611)),
             p67 = madd(r, 0.00019841170270440068401, splat(0.0013888888932488598181)),
             p89 = madd(r, 2.764018079620985113e-6, splat(0.000024801504346997687255));
  const VecD q0 = madd(p23, r2, p01), q1 = madd(p67, r2, p45), q2 = madd(r2, 2.7626357241447222855e-7, p89);
  const VecD p = madd(q2, r8, madd(q1, r4, q0));
  const VecU bits = toBits(p) + (toBits(k) << 52);
  return fromBits(bits & ~under);
}

// ---------------------------------------------------------------------------------------------------------------
// Passes over the padded SoA buffers: dx, dy, dz = (x - x_a)/h, g = -gamma |d|^2 (kMasked if dropped), w weights.

struct Moments {
  double z, s[3], m[6];   // sum w, sum w d, sum w d (x) d as xx xy xz yy yz zz
};

Moments accumulate(int nPad, const double* w, const double* dx, const double* dy, const double* dz) {
  VecD z{}, sx{}, sy{}, sz{}, xx{}, xy{}, xz{}, yy{}, yz{}, zz{};
  for (int a = 0; a < nPad; a += kLanes) {
    const VecD wa = load(w + a), x = load(dx + a), y = load(dy + a), zc = load(dz + a);
    const VecD wx = wa * x, wy = wa * y, wz = wa * zc;
    z += wa;
    sx += wx;
    sy += wy;
    sz += wz;
    xx = madd(wx, x, xx);
    xy = madd(wx, y, xy);
    xz = madd(wx, zc, xz);
    yy = madd(wy, y, yy);
    yz = madd(wy, zc, yz);
    zz = madd(wz, zc, zz);
  }
  return Moments{horizontalSum(z),
                 {horizontalSum(sx), horizontalSum(sy), horizontalSum(sz)},
                 {horizontalSum(xx), horizontalSum(xy), horizontalSum(xz), horizontalSum(yy), horizontalSum(yz),
                  horizontalSum(zz)}};
}

// w_a = exp(g_a + lambda . d_a - shift). Separate from accumulate(): fused, the loop runs out of registers.
template <bool Shifted>
void exponentPass(int nPad, const double* dx, const double* dy, const double* dz, const double* g,
                  const Eigen::Vector3d& lambda, double shift, double* w) {
  const double l0 = lambda[0], l1 = lambda[1], l2 = lambda[2];
  for (int a = 0; a < nPad; a += kLanes) {
    VecD f = load(g + a);
    if constexpr (Shifted) f -= shift;
    store(w + a, expOf(madd(l2, load(dz + a), madd(l1, load(dy + a), madd(l0, load(dx + a), f)))));
  }
}

// w_a <- w_a scale exp(delta . d_a) by the Taylor polynomial of exp of the given degree, |t| = |delta . d_a| <= tau:
// degree 3 for tau <= 2^-13, 5 for tau <= 2^-8, 7 for tau <= 2^-5 keep the truncation below 3e-17 relative.
template <int Degree>
void multiplicativeUpdate(int nPad, const double* dx, const double* dy, const double* dz,
                          const Eigen::Vector3d& delta, double scale, double* w) {
  const double t0 = delta[0], t1 = delta[1], t2c = delta[2];
  const double c0 = scale, c1 = scale, c2 = scale / 2, c3 = scale / 6, c4 = scale / 24, c5 = scale / 120,
               c6 = scale / 720, c7 = scale / 5040;
  for (int a = 0; a < nPad; a += kLanes) {
    const VecD t = madd(t2c, load(dz + a), madd(t1, load(dy + a), t0 * load(dx + a)));
    const VecD t2 = t * t;
    VecD e = madd(madd(t, c3, splat(c2)), t2, madd(t, c1, splat(c0)));
    if constexpr (Degree == 5) e = madd(madd(t, c5, splat(c4)), t2 * t2, e);
    if constexpr (Degree == 7) e = madd(madd(madd(t, c7, splat(c6)), t2, madd(t, c5, splat(c4))), t2 * t2, e);
    store(w + a, load(w + a) * e);
  }
}

// Degree of the multiplicative update for a step with |delta| R = tau; 0 if tau is too large for it.
inline int taylorDegree(double tau) {
  if (tau <= 0x1p-13) return 3;
  if (tau <= 0x1p-8) return 5;
  if (tau <= 0x1p-5) return 7;
  return 0;
}

// Largest active exponent g_a + lambda . d_a (exact shift for large |lambda|; rare, so scalar).
double maxExponent(int n, const double* dx, const double* dy, const double* dz, const double* g,
                   const Eigen::Vector3d& lambda) {
  double m = kMasked;
  for (int a = 0; a < n; ++a)
    if (g[a] > kMasked) m = std::max(m, g[a] + lambda[0] * dx[a] + lambda[1] * dy[a] + lambda[2] * dz[a]);
  return m;
}

// True if every active node satisfies d_a . u > tol: u separates x from the nodes, so x is outside their hull.
bool separates(int n, const double* dx, const double* dy, const double* dz, const double* g,
               const Eigen::Vector3d& u, double tol) {
  for (int a = 0; a < n; ++a)
    if (g[a] > kMasked && u[0] * dx[a] + u[1] * dy[a] + u[2] * dz[a] <= tol) return false;
  return true;
}

// ---------------------------------------------------------------------------------------------------------------
// 3x3 symmetric LDL^T without pivoting: fails when a pivot is <= floor (J is SPD in exact arithmetic, so a small
// pivot means numerical singularity).
struct Ldlt3 {
  double l10, l20, l21, i0, i1, i2;   // unit lower factor and reciprocal pivots
};

bool factorLdlt(const Eigen::Matrix3d& a, double floor, Ldlt3& f) {
  const double d0 = a(0, 0);
  if (!(d0 > floor)) return false;
  f.i0 = 1.0 / d0;
  f.l10 = a(1, 0) * f.i0;
  f.l20 = a(2, 0) * f.i0;
  const double d1 = a(1, 1) - f.l10 * a(1, 0);
  if (!(d1 > floor)) return false;
  f.i1 = 1.0 / d1;
  f.l21 = (a(2, 1) - f.l20 * a(1, 0)) * f.i1;
  const double d2 = a(2, 2) - f.l20 * a(2, 0) - f.l21 * f.l21 * d1;
  if (!(d2 > floor)) return false;
  f.i2 = 1.0 / d2;
  return true;
}

Eigen::Vector3d solveLdlt(const Ldlt3& f, const Eigen::Vector3d& b) {
  const double y0 = b[0], y1 = b[1] - f.l10 * y0, y2 = b[2] - f.l20 * y0 - f.l21 * y1;
  const double z0 = y0 * f.i0, z1 = y1 * f.i1, z2 = y2 * f.i2;
  const double x2 = z2, x1 = z1 - f.l21 * x2, x0 = z0 - f.l10 * x1 - f.l20 * x2;
  return Eigen::Vector3d(x0, x1, x2);
}

Eigen::Matrix3d inverseLdlt(const Ldlt3& f) {
  Eigen::Matrix3d inv;
  inv.col(0) = solveLdlt(f, Eigen::Vector3d::UnitX());
  inv.col(1) = solveLdlt(f, Eigen::Vector3d::UnitY());
  inv.col(2) = solveLdlt(f, Eigen::Vector3d::UnitZ());
  return inv;
}

// ---------------------------------------------------------------------------------------------------------------
// Newton on log Z in units of h.

constexpr double kRegularizeBelow = 1e-12;   // pivot / trace(J) below which J + |r| I is used for the step
constexpr double kSingularBelow = 1e-14;     // pivot / trace(J) below which J^{-1} (gradients) is not trusted
constexpr double kArmijo = 1e-4;
constexpr int kMaxHalvings = 30;
constexpr double kShiftAbove = 600.0;        // |lambda| R beyond which exponents are shifted by their maximum
constexpr double kSuspicious = 50.0;         // |lambda| R beyond which the outside-hull test runs
constexpr double kDiverged = 1e4;            // |lambda| R beyond which lambda is taken as diverging
constexpr double kSeparationTol = 1e-9;      // in units of h
constexpr int kSuspiciousIteration = 8;

class NewtonState {
 public:
  NewtonState(int n, int nPad, double radius, double* dx, double* dy, double* dz, double* g, double* w)
      : n_(n), nPad_(nPad), radius_(radius), dx_(dx), dy_(dy), dz_(dz), g_(g), w_(w) {}

  // Weights from scratch at lambda. Exponents g_a + lambda . d_a lie in [ln Tol0 - |lambda| R, |lambda| R]
  // (g_a <= 0), so for |lambda| R <= kShiftAbove neither Z nor any moment can overflow and no shift is needed.
  void evaluate(const Eigen::Vector3d& lambda) {
    lambda_ = lambda;
    double shift = 0.0;
    Moments m{};
    if (lambda.norm() * radius_ <= kShiftAbove) {
      exponentPass<false>(nPad_, dx_, dy_, dz_, g_, lambda, 0.0, w_);
      m = accumulate(nPad_, w_, dx_, dy_, dz_);
    }
    if (!(m.z > 1e-200)) {   // large |lambda| or every weight underflowed: shift by the largest exponent
      shift = maxExponent(n_, dx_, dy_, dz_, g_, lambda);
      exponentPass<true>(nPad_, dx_, dy_, dz_, g_, lambda, shift, w_);
      m = accumulate(nPad_, w_, dx_, dy_, dz_);
    }
    setMoments(m);
    logZBase_ = std::log(m.z) + shift;
    zProduct_ = 1.0;
  }

  // Weights at lambda + delta from those at lambda by a Taylor update (degree from taylorDegree(|delta| R)).
  void step(const Eigen::Vector3d& delta, int degree) {
    lambda_ += delta;
    if (degree == 3) multiplicativeUpdate<3>(nPad_, dx_, dy_, dz_, delta, invZ_, w_);
    else if (degree == 5) multiplicativeUpdate<5>(nPad_, dx_, dy_, dz_, delta, invZ_, w_);
    else multiplicativeUpdate<7>(nPad_, dx_, dy_, dz_, delta, invZ_, w_);
    // Separate passes: fused with accumulate(), the loop spills registers and was measured 25-40% slower.
    const Moments m = accumulate(nPad_, w_, dx_, dy_, dz_);
    setMoments(m);
    zProduct_ *= m.z;   // each factor is close to 1; the log is only taken when a line search needs it
  }

  const Eigen::Vector3d& lambda() const { return lambda_; }
  const Eigen::Vector3d& residual() const { return r_; }
  const Eigen::Matrix3d& hessian() const { return j_; }
  double logZ() const { return logZBase_ + std::log(zProduct_); }
  double invZ() const { return invZ_; }
  bool separatedBy(const Eigen::Vector3d& u) const { return separates(n_, dx_, dy_, dz_, g_, u, kSeparationTol); }

 private:
  void setMoments(const Moments& m) {
    invZ_ = 1.0 / m.z;
    const double r0 = m.s[0] * invZ_, r1 = m.s[1] * invZ_, r2 = m.s[2] * invZ_;
    r_ = Eigen::Vector3d(r0, r1, r2);
    j_(0, 0) = m.m[0] * invZ_ - r0 * r0;
    j_(1, 1) = m.m[3] * invZ_ - r1 * r1;
    j_(2, 2) = m.m[5] * invZ_ - r2 * r2;
    j_(0, 1) = j_(1, 0) = m.m[1] * invZ_ - r0 * r1;
    j_(0, 2) = j_(2, 0) = m.m[2] * invZ_ - r0 * r2;
    j_(1, 2) = j_(2, 1) = m.m[4] * invZ_ - r1 * r2;
  }

  int n_, nPad_;
  double radius_;
  double *dx_, *dy_, *dz_, *g_, *w_;
  Eigen::Vector3d lambda_ = Eigen::Vector3d::Zero(), r_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d j_ = Eigen::Matrix3d::Zero();
  double logZBase_ = 0.0, zProduct_ = 1.0, invZ_ = 1.0;
};

// Runs Newton from lambda (units of 1/h); on return the state holds the final weights.
LmeResult newton(NewtonState& s, double radius, const LmeParameters& params, const Eigen::Vector3d& lambda0) {
  LmeResult res;
  res.status = LmeStatus::NotConverged;
  s.evaluate(lambda0);
  int it = 0;
  for (;;) {
    const double rn = s.residual().norm();
    res.residual = rn;
    if (!std::isfinite(rn) || !std::isfinite(s.invZ())) break;
    if (rn <= params.newtonTolerance) {
      res.status = LmeStatus::Converged;
      break;
    }
    if (it >= params.maxNewtonIterations) break;

    const Eigen::Matrix3d& j = s.hessian();
    const double trace = j.trace();
    Ldlt3 f;
    bool regularized = false;
    if (!factorLdlt(j, kRegularizeBelow * trace, f)) {
      regularized = true;
      Eigen::Matrix3d jr = j;
      jr.diagonal().array() += std::max(rn, kRegularizeBelow * std::abs(trace));
      if (!factorLdlt(jr, 0.0, f)) break;
    }
    const Eigen::Vector3d delta = -solveLdlt(f, s.residual());

    const double lambdaRadius = s.lambda().norm() * radius;
    if (regularized || lambdaRadius > kSuspicious || it >= kSuspiciousIteration) {
      if (lambdaRadius > kDiverged || s.separatedBy(s.residual() / rn)) {
        res.status = LmeStatus::OutsideConvexHull;
        break;
      }
    }

    const int degree = taylorDegree(delta.norm() * radius);
    if (degree > 0) {   // small step (quadratic regime): full step, multiplicative update
      s.step(delta, degree);
      ++it;
      continue;
    }
    // Damped step: backtracking until log Z decreases sufficiently (slack for round-off in log Z).
    const Eigen::Vector3d lambdaOld = s.lambda();
    const double logZOld = s.logZ(), slope = s.residual().dot(delta);
    const double slack = 8.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(logZOld));
    bool accepted = false;
    double t = 1.0;
    for (int k = 0; k < kMaxHalvings; ++k, t *= 0.5) {
      s.evaluate(lambdaOld + t * delta);
      if (s.logZ() <= logZOld + kArmijo * t * slope + slack) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      s.evaluate(lambdaOld);
      res.residual = s.residual().norm();
      break;
    }
    ++it;
  }
  res.iterations = it;
  return res;
}

// ---------------------------------------------------------------------------------------------------------------
// One point: gather, solve, write outputs.

void zeroOutputs(int n, double* shape, double* gradient) {
  std::fill(shape, shape + n, 0.0);
  if (gradient) std::fill(gradient, gradient + 3 * n, 0.0);
}

// dx, dy, dz <- coordinates of the neighbours: nodeCoords + 3 row[a] (row == nullptr: nodeCoords + 3 a). Scalar:
// AVX2 gather instructions (vgatherqpd) were tried and measured no faster.
inline void gatherCoordinates(int n, const double* nodeCoords, const std::int32_t* row, double* dx, double* dy,
                              double* dz) {
  for (int a = 0; a < n; ++a) {
    const double* xa = nodeCoords + 3 * static_cast<std::size_t>(row != nullptr ? row[a] : a);
    dx[a] = xa[0];
    dy[a] = xa[1];
    dz[a] = xa[2];
  }
}

// buffer: 5 arrays of capacity doubles (dx, dy, dz, g, w).
LmeResult evaluatePoint(const double* x, double h, int n, const double* nodeCoords, const std::int32_t* row,
                        const LmeParameters& params, double logTolerance, double* lambda, double* shape,
                        double* gradient, double* buffer, std::size_t capacity) {
  LmeResult res;
  double* const dx = buffer;
  double* const dy = buffer + capacity;
  double* const dz = buffer + 2 * capacity;
  double* const g = buffer + 3 * capacity;
  double* const w = buffer + 4 * capacity;
  if (!(h > 0.0) || !std::isfinite(h) || !std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) {
    zeroOutputs(n, shape, gradient);
    res.status = LmeStatus::InvalidInput;
    return res;
  }
  // Gather the neighbour coordinates, then scale, weigh and mask them vectorised.
  const double invH = 1.0 / h;
  const int nPad = (n + kPad - 1) / kPad * kPad;
  gatherCoordinates(n, nodeCoords, row, dx, dy, dz);
  for (int a = n; a < nPad; ++a) {   // padding: d = 0, masked below
    dx[a] = x[0];
    dy[a] = x[1];
    dz[a] = x[2];
  }
  const VecD lnTol = splat(logTolerance);
  const double x0 = x[0], x1 = x[1], x2 = x[2], minusGamma = -params.gamma;
  VecU activeCount{};
  VecD maxD2{}, sumD2{};
  for (int a = 0; a < nPad; a += kLanes) {
    const VecD ux = (x0 - load(dx + a)) * invH, uy = (x1 - load(dy + a)) * invH,
               uz = (x2 - load(dz + a)) * invH;
    const VecD d2 = ux * ux + uy * uy + uz * uz, ga = minusGamma * d2;
    const VecU dropped = lessMask(ga, lnTol);
    sumD2 += d2;   // NaN or infinite if any coordinate is
    activeCount += ~dropped & 1;
    maxD2 = maximum(maxD2, select(dropped, splat(0.0), d2));
    // Dropped nodes get d = 0: their weight is 0, and a huge d could overflow the Taylor update (0 * inf).
    store(dx + a, fromBits(toBits(ux) & ~dropped));
    store(dy + a, fromBits(toBits(uy) & ~dropped));
    store(dz + a, fromBits(toBits(uz) & ~dropped));
    store(g + a, select(dropped, splat(kMasked), ga));
  }
  for (int a = n; a < nPad; ++a) g[a] = kMasked;
  std::uint64_t lanesActive[kLanes];
  double lanesMax[kLanes];
  std::memcpy(lanesActive, &activeCount, sizeof activeCount);
  std::memcpy(lanesMax, &maxD2, sizeof maxD2);
  std::int64_t active = -(nPad - n);   // padding entries (d = 0) were counted as active
  double maxDist2 = 0.0;
  for (int l = 0; l < kLanes; ++l) {
    active += static_cast<std::int64_t>(lanesActive[l]);
    maxDist2 = std::max(maxDist2, lanesMax[l]);
  }
  if (!std::isfinite(horizontalSum(sumD2))) {
    zeroOutputs(n, shape, gradient);
    res.status = LmeStatus::InvalidInput;
    return res;
  }
  if (active < 4) {
    zeroOutputs(n, shape, gradient);
    res.status = LmeStatus::TooFewNeighbors;
    return res;
  }

  const double radius = std::sqrt(maxDist2);
  Eigen::Vector3d lambda0(lambda[0] * h, lambda[1] * h, lambda[2] * h);
  if (!lambda0.allFinite()) lambda0.setZero();
  NewtonState state(n, nPad, radius, dx, dy, dz, g, w);
  res = newton(state, radius, params, lambda0);

  // Gradients need J^{-1}; a singular J after convergence is reported (coplanar nodes, degenerate hull).
  bool haveInverse = false;
  Eigen::Matrix3d jInvOverH = Eigen::Matrix3d::Zero();
  if (res.status == LmeStatus::Converged || res.status == LmeStatus::NotConverged) {
    Ldlt3 f;
    if (factorLdlt(state.hessian(), kSingularBelow * state.hessian().trace(), f)) {
      haveInverse = true;
      jInvOverH = inverseLdlt(f) * invH;
    } else if (res.status == LmeStatus::Converged) {
      res.status = LmeStatus::SingularHessian;
    }
  }

  // p_a = w_a / Z and grad p_a = -p_a J^{-1} (d_a - r) / h (d, r in units of h), stored interleaved x y z.
  // Centring d_a by r (zero at the solution) makes sum grad p_a = -J^{-1} (r - r) = 0 and
  // sum x_a (x) grad p_a = J J^{-1} = I hold to round-off whatever the Newton residual, instead of to O(|r| |x|).
  const double invZ = state.invZ();
  const int nFull = n / kLanes * kLanes;   // packets entirely inside the output arrays
  if (gradient != nullptr && haveInverse) {
    const Eigen::Matrix3d& m = jInvOverH;
    const Eigen::Vector3d& r = state.residual();
    for (int a = 0; a < nPad; a += kLanes) {
      const VecD p = load(w + a) * invZ, ux = load(dx + a) - r[0], uy = load(dy + a) - r[1], uz = load(dz + a) - r[2];
      const VecD gx = -p * madd(m(0, 2), uz, madd(m(0, 1), uy, m(0, 0) * ux));
      const VecD gy = -p * madd(m(1, 2), uz, madd(m(1, 1), uy, m(1, 0) * ux));
      const VecD gz = -p * madd(m(2, 2), uz, madd(m(2, 1), uy, m(2, 0) * ux));
      if (a < nFull) {
        store(shape + a, p);
        storeInterleaved(gradient + 3 * a, gx, gy, gz);
      } else {   // last partial packet: through the scratch buffers
        store(w + a, p);
        store(dx + a, gx);
        store(dy + a, gy);
        store(dz + a, gz);
      }
    }
    for (int a = nFull; a < n; ++a) {
      shape[a] = w[a];
      gradient[3 * a] = dx[a];
      gradient[3 * a + 1] = dy[a];
      gradient[3 * a + 2] = dz[a];
    }
  } else {
    for (int a = 0; a < n; ++a) shape[a] = w[a] * invZ;
    if (gradient) std::fill(gradient, gradient + 3 * n, 0.0);
  }

  if (res.status == LmeStatus::OutsideConvexHull) {
    lambda[0] = lambda[1] = lambda[2] = 0.0;   // a diverged lambda is a bad warm start
  } else {
    const Eigen::Vector3d& l = state.lambda();
    lambda[0] = l[0] * invH;
    lambda[1] = l[1] * invH;
    lambda[2] = l[2] * invH;
  }
  return res;
}

}  // namespace

int kernelLanes() { return kLanes; }

void expForTesting(const double* x, double* y, std::size_t n) {
  std::size_t i = 0;
  for (; i + kLanes <= n; i += kLanes) store(y + i, expOf(load(x + i)));
  if (i < n) {
    double in[kLanes], out[kLanes];
    for (int l = 0; l < kLanes; ++l) in[l] = i + l < n ? x[i + l] : 0.0;
    store(out, expOf(load(in)));
    for (std::size_t l = 0; i + l < n; ++l) y[i + l] = out[l];
  }
}

LmeResult evaluatePointKernel(const double* x, double h, int n, const double* nodeCoords, const std::int32_t* row,
                              const LmeParameters& params, double logTolerance, double* lambda, double* shape,
                              double* gradient, double* buffer, std::size_t capacity) {
  return evaluatePoint(x, h, n, nodeCoords, row, params, logTolerance, lambda, shape, gradient, buffer, capacity);
}

#undef HOTM_LME_VEC256
#undef HOTM_LME_FMA
