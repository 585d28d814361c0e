"""Analytic heat-conduction reference solutions for the HOTM verification suite.

Dependencies: numpy (required), scipy (OPTIONAL).
    scipy is used only when importable (Debian package ``python3-scipy``):
    scipy.special.erfc for speed and scipy.integrate.solve_ivp (DOP853) in
    sphere_mixed_temperature.  Without scipy every function still works
    (math.erfc vectorised, own quadrature, root finders and an own embedded
    Runge-Kutta), only slower.

All quantities are SI.  The formulas follow
shared/reference/verification_formulas.md (the workspace reference beside this repository) section 3; textbook sources:
C&J = Carslaw & Jaeger, "Conduction of Heat in Solids", 2nd ed. (1959).  Section numbers are
quoted as in the reference file / from memory; equation numbers were not re-checked.

Functions
  ierfc, semi_infinite_flux(x,t,q,k,alpha,depth=None), semi_infinite_step(x,t,alpha)
  slab_dirichlet(x,t,L,alpha), slab_convection(x,t,L,alpha,Bi), slab_convection_roots(Bi,n),
  slab_convection_coefficients(Bi,n)
  gaussian_centre_semi_infinite(t,P,a,k,alpha), gaussian_stationary(r,z,t,P,a,k,rho,c),
  gaussian_stationary_box(x,y,z,t,P,a,k,rho,c,box), gaussian_truncated_fraction(Rt,w)
  moving_gaussian_box(x,y,z,t,P_abs,sigma,v,x_start,k,rho,c,box,t_on=0),
  eagar_tsai(xi,y,z,P_abs,sigma,v,k,rho,c), rosenthal(xi,y,z,Q,v,k,alpha),
  rosenthal_tail_length(Q,k,dT), rosenthal_front_length(Q,v,k,alpha,dT),
  rosenthal_width(Q,v,k,alpha,dT), rosenthal_width_asymptotic(Q,v,rho,c,dT)
  isotherm_width(f,dT,x_range,y_max=None), isotherm_depth(f,dT,x_range,z_max=None),
  isotherm_extent_x(f,dT,x_range)
  neumann_lambda(St), stefan_front(t,St,alpha_l), stefan_liquid_temperature(x,t,Tw,Tm,alpha_l,St),
  neumann_two_phase_lambda(...), apparent_heat_capacity(...), latent_fraction_within(n)
  sphere_convection_theta(t,h,rho,c,R), sphere_radiation_time(T,T0,Tinf,eps,rho,c,R),
  sphere_radiation_temperature(t,T0,Tinf,eps,rho,c,R), sphere_mixed_temperature(t,T0,Tinf,h,eps,rho,c,R)
  observed_order(h,err) -> (fit, pairwise), convergence_fit(h,err) -> (p, C)
"""

import math
from collections import namedtuple

import numpy as np

try:  # optional acceleration / ODE integrator
    import scipy.special as _sps
    import scipy.integrate as _spi
    HAVE_SCIPY = True
except Exception:  # pragma: no cover - depends on the installation
    _sps = None
    _spi = None
    HAVE_SCIPY = False

SQRT_PI = math.sqrt(math.pi)
SIGMA_SB = 5.670374419e-8  # Stefan-Boltzmann constant, W/m^2/K^4 (CODATA 2018, exact)

_erfc_py = np.frompyfunc(math.erfc, 1, 1)
_erf_py = np.frompyfunc(math.erf, 1, 1)


def _erfc(z):
    """Vectorised complementary error function (float64 array)."""
    z = np.asarray(z, dtype=float)
    if HAVE_SCIPY:
        return _sps.erfc(z)
    return np.asarray(_erfc_py(z), dtype=float)


def _erf(z):
    z = np.asarray(z, dtype=float)
    if HAVE_SCIPY:
        return _sps.erf(z)
    return np.asarray(_erf_py(z), dtype=float)


def _scalar_or_array(a):
    a = np.asarray(a, dtype=float)
    return float(a) if a.ndim == 0 else a


# ---------------------------------------------------------------------------
# 1. Semi-infinite solid / finite slab under constant surface flux
# ---------------------------------------------------------------------------

def ierfc(z):
    """First integral of erfc: ierfc(z) = int_z^inf erfc(s) ds = e^{-z^2}/sqrt(pi) - z erfc(z).

    (C&J Appendix II.)  For z >= 2 the cancellation-free continued fraction
    ierfc(z) = e^{-z^2}/sqrt(pi) * R/(z+R),  R = (1/2)/(z+1/(z+(3/2)/(z+2/(z+...))))
    (from the Laplace continued fraction of erfc) is used, so the result keeps
    full relative accuracy deep in the tail.  Vectorised.
    """
    z = np.asarray(z, dtype=float)
    out = np.empty_like(z)
    small = z < 2.0
    zs = z[small]
    out[small] = np.exp(-zs * zs) / SQRT_PI - zs * _erfc(zs)
    zl = z[~small]
    if zl.size:
        # continued fraction, evaluated bottom-up with a fixed depth (enough for z >= 2)
        nterm = 120
        r = np.zeros_like(zl)
        for k in range(nterm, 0, -1):
            r = (0.5 * k) / (zl + r)
        # r = (1/2)/(z + 1/(z + ...)) now
        out[~small] = np.exp(-zl * zl) / SQRT_PI * r / (zl + r)
    return _scalar_or_array(out)


def semi_infinite_flux(x, t, q, k, alpha, depth=None, method="auto"):
    """Temperature rise under a constant surface flux q switched on at t = 0.

    Semi-infinite solid x >= 0 (C&J sec. 2.9):
        dT = (2 q / k) sqrt(alpha t) ierfc(x / (2 sqrt(alpha t)))
    Finite slab 0 <= x <= D = depth with the face x = D adiabatic: method of
    images (C&J sec. 3.3 / 2.9)
        dT = (2q/k) sqrt(alpha t) sum_{n>=0} [ierfc((2nD+x)/(2 sqrt(alpha t)))
                                              + ierfc((2(n+1)D-x)/(2 sqrt(alpha t)))]
    summed until the added terms are < 1e-16 of the sum.  For Fo = alpha t/D^2 > 1
    the equivalent, faster-converging cosine series (C&J sec. 3.3) is used:
        dT = q t/(rho c D) + (q D/k)[(3X^2 - D^2)/(6 D^2)
             - (2/pi^2) sum_n (-1)^n/n^2 exp(-n^2 pi^2 Fo) cos(n pi X/D)],  X = D - x.
    x may be an array; t, q, k, alpha scalars.  Returns 0 for t <= 0.
    method ('auto' | 'images' | 'fourier') forces one finite-depth form (for cross-checks).
    """
    x = np.asarray(x, dtype=float)
    if t <= 0.0:
        return _scalar_or_array(np.zeros_like(x))
    s = math.sqrt(alpha * t)
    pref = 2.0 * q / k * s
    if depth is None:
        return _scalar_or_array(pref * ierfc(x / (2.0 * s)))
    D = float(depth)
    Fo = alpha * t / D ** 2
    use_fourier = (Fo > 1.0) if method == "auto" else (method == "fourier")
    if use_fourier:
        X = D - x
        acc = (3.0 * X * X - D * D) / (6.0 * D * D)
        nmax = int(math.ceil(math.sqrt(42.0 / (math.pi ** 2 * Fo)))) + 2
        ser = np.zeros_like(x)
        for n in range(1, nmax + 1):
            ser += (-1.0) ** n / n ** 2 * math.exp(-(n * math.pi) ** 2 * Fo) * np.cos(n * math.pi * X / D)
        rho_c = k / alpha
        return _scalar_or_array(q * t / (rho_c * D) + q * D / k * (acc - 2.0 / math.pi ** 2 * ser))
    total = np.zeros_like(x)
    n = 0
    while True:
        term = ierfc((2 * n * D + x) / (2 * s)) + ierfc((2 * (n + 1) * D - x) / (2 * s))
        total = total + term
        n += 1
        if np.all(np.abs(term) <= 1e-16 * np.abs(total)) or n > 100000:
            break
    return _scalar_or_array(pref * total)


def semi_infinite_step(x, t, alpha):
    """Step change of surface temperature on a semi-infinite solid (C&J sec. 2.4):
    theta = (T - T0)/(Ts - T0) = erfc(x / (2 sqrt(alpha t)))."""
    x = np.asarray(x, dtype=float)
    if t <= 0.0:
        return _scalar_or_array(np.where(x == 0.0, 1.0, 0.0))
    return _scalar_or_array(_erfc(x / (2.0 * math.sqrt(alpha * t))))


# ---------------------------------------------------------------------------
# 2. Transient slab -L < x < L
# ---------------------------------------------------------------------------

def slab_dirichlet(x, t, L, alpha):
    """theta/theta0 = (T - Ts)/(Ti - Ts) in the slab -L < x < L, surfaces held at Ts.

    Fourier series (C&J sec. 3.3), Fo = alpha t / L^2:
        theta/theta0 = sum_n 4(-1)^n/((2n+1)pi) cos((2n+1) pi x/(2L)) exp(-(2n+1)^2 pi^2 Fo/4)
    For Fo < 0.25 the equivalent image (erfc) form (C&J sec. 3.4) is used:
        theta/theta0 = 1 - sum_n (-1)^n [erfc(((2n+1)L - x)/(2 sqrt(alpha t)))
                                         + erfc(((2n+1)L + x)/(2 sqrt(alpha t)))]
    Both are summed to < 1e-17.  x array or scalar, t scalar; t <= 0 gives 1.
    """
    x = np.asarray(x, dtype=float)
    if t <= 0.0:
        return _scalar_or_array(np.ones_like(x))
    Fo = alpha * t / L ** 2
    if Fo < 0.25:
        return _scalar_or_array(_slab_dirichlet_images(x, t, L, alpha))
    return _scalar_or_array(_slab_dirichlet_fourier(x, Fo, L))


def _slab_dirichlet_fourier(x, Fo, L, nmax=None):
    if nmax is None:
        # exp(-(2n+1)^2 pi^2 Fo / 4) < 1e-18
        nmax = int(math.ceil((math.sqrt(4.0 * 41.5 / (math.pi ** 2 * Fo)) - 1.0) / 2.0)) + 2
    s = np.zeros_like(np.asarray(x, dtype=float))
    for n in range(nmax + 1):
        m = 2 * n + 1
        s += 4.0 * (-1) ** n / (m * math.pi) * np.cos(m * math.pi * x / (2.0 * L)) \
            * math.exp(-(m * math.pi) ** 2 * Fo / 4.0)
    return s


def _slab_dirichlet_images(x, t, L, alpha):
    d = 2.0 * math.sqrt(alpha * t)
    s = np.zeros_like(np.asarray(x, dtype=float))
    n = 0
    while True:
        term = (-1) ** n * (_erfc(((2 * n + 1) * L - x) / d) + _erfc(((2 * n + 1) * L + x) / d))
        s = s + term
        n += 1
        if np.all(np.abs(term) < 1e-18) or n > 10000:
            break
    return 1.0 - s


def slab_convection_roots(Bi, n):
    """First n positive roots zeta_1..zeta_n of zeta tan(zeta) = Bi (Bi >= 0).

    Root j (0-based) lies in [j pi, (j + 1/2) pi]; it is bracketed there and found by
    vectorised bisection of f = zeta sin(zeta) - Bi cos(zeta) (no poles), polished by
    Newton.  Bi = inf gives (j+1/2) pi.  (C&J ch. 3, slab with surface heat transfer; Incropera Table 5.1.)
    """
    j = np.arange(n, dtype=float)
    if Bi == 0.0:
        return j * math.pi
    if math.isinf(Bi):
        return (j + 0.5) * math.pi
    if Bi < 0:
        raise ValueError("Bi must be >= 0")
    lo = j * math.pi
    hi = (j + 0.5) * math.pi

    def f(z):
        return z * np.sin(z) - Bi * np.cos(z)

    flo = f(lo)
    for _ in range(64):
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        same = np.sign(fm) == np.sign(flo)
        lo = np.where(same, mid, lo)
        flo = np.where(same, fm, flo)
        hi = np.where(same, hi, mid)
    z = 0.5 * (lo + hi)
    for _ in range(2):
        fp = np.sin(z) + z * np.cos(z) + Bi * np.sin(z)
        znew = z - f(z) / fp
        z = np.where((znew >= j * math.pi) & (znew <= (j + 0.5) * math.pi), znew, z)
    return z


def slab_convection_coefficients(Bi, n):
    """(zeta_n, C_n) with C_n = 4 sin(zeta_n)/(2 zeta_n + sin(2 zeta_n)) (Incropera sec. 5.5)."""
    z = slab_convection_roots(Bi, n)
    return z, 4.0 * np.sin(z) / (2.0 * z + np.sin(2.0 * z))


def slab_convection(x, t, L, alpha, Bi, nterms=None):
    """theta/theta0 = (T - Tinf)/(Ti - Tinf) in -L < x < L with convection h at x = +-L.

    theta/theta0 = sum_n C_n exp(-zeta_n^2 Fo) cos(zeta_n x / L),  zeta_n tan zeta_n = Bi,
    C_n = 4 sin zeta_n/(2 zeta_n + sin 2 zeta_n), Fo = alpha t/L^2, Bi = h L/k
    (C&J ch. 3; Incropera sec. 5.5).  Number of terms: max(50, enough for
    exp(-zeta_N^2 Fo) < 1e-17).  Accurate for all Fo > 0 (at very small Fo the series
    needs ~sqrt(40/Fo)/pi terms; capped at 200000).  t <= 0 returns 1.
    """
    x = np.asarray(x, dtype=float)
    if t <= 0.0:
        return _scalar_or_array(np.ones_like(x))
    Fo = alpha * t / L ** 2
    if nterms is None:
        nterms = max(50, int(math.ceil(math.sqrt(40.0 / Fo) / math.pi)) + 3)
        nterms = min(nterms, 200000)
    z, C = slab_convection_coefficients(Bi, nterms)
    w = C * np.exp(-z * z * Fo)
    xr = x.reshape(-1) / L
    out = np.zeros(xr.shape)
    chunk = max(1, 2000000 // max(1, nterms))
    for i0 in range(0, xr.size, chunk):
        out[i0:i0 + chunk] = np.cos(np.outer(xr[i0:i0 + chunk], z)) @ w
    return _scalar_or_array(out.reshape(x.shape))


# ---------------------------------------------------------------------------
# 7. Convergence helpers
# ---------------------------------------------------------------------------

ObservedOrder = namedtuple("ObservedOrder", ["fit", "pairwise"])


def observed_order(h, err):
    """Observed order of convergence.

    Returns ObservedOrder(fit, pairwise) (a 2-tuple):
      fit      -- least-squares slope p of log(err) = log(C) + p log(h) over all points
                  with finite err > 0 and h > 0 (nan if fewer than 2 such points, or all h equal);
      pairwise -- numpy array of len(h)-1 orders between consecutive resolutions,
                  log(err_i/err_{i+1}) / log(h_i/h_{i+1}); nan where an error is zero,
                  negative or non-finite, or h_i == h_{i+1}.
    Input order is kept (sort h yourself if you want monotone pairs).
    """
    h = np.asarray(h, dtype=float).reshape(-1)
    e = np.asarray(err, dtype=float).reshape(-1)
    if h.shape != e.shape:
        raise ValueError("h and err must have the same length")
    ok = np.isfinite(h) & np.isfinite(e) & (h > 0) & (e > 0)
    if ok.sum() >= 2 and np.ptp(np.log(h[ok])) > 0:
        lh, le = np.log(h[ok]), np.log(e[ok])
        A = np.vstack([lh, np.ones_like(lh)]).T
        fit = float(np.linalg.lstsq(A, le, rcond=None)[0][0])
    else:
        fit = float("nan")
    pw = np.full(max(0, h.size - 1), np.nan)
    for i in range(h.size - 1):
        if ok[i] and ok[i + 1] and h[i] != h[i + 1]:
            pw[i] = math.log(e[i] / e[i + 1]) / math.log(h[i] / h[i + 1])
    return ObservedOrder(fit, pw)


def convergence_fit(h, err):
    """Least-squares fit err ~ C h^p over valid points; returns (p, C) (nan, nan if impossible)."""
    h = np.asarray(h, dtype=float).reshape(-1)
    e = np.asarray(err, dtype=float).reshape(-1)
    ok = np.isfinite(h) & np.isfinite(e) & (h > 0) & (e > 0)
    if ok.sum() < 2 or np.ptp(np.log(h[ok])) == 0:
        return float("nan"), float("nan")
    p, lc = np.polyfit(np.log(h[ok]), np.log(e[ok]), 1)
    return float(p), float(math.exp(lc))


# ---------------------------------------------------------------------------
# Numerical utilities (own implementations, no scipy needed)
# ---------------------------------------------------------------------------

_EPS = np.finfo(float).eps


def _brentq(f, a, b, xtol=0.0, rtol=4 * _EPS, maxiter=300):
    """Brent's root finder on a sign-changing bracket [a, b] (Numerical Recipes zbrent)."""
    fa, fb = f(a), f(b)
    if fa == 0.0:
        return a
    if fb == 0.0:
        return b
    if (fa > 0) == (fb > 0):
        raise ValueError("root not bracketed: f(%g)=%g, f(%g)=%g" % (a, fa, b, fb))
    c, fc = a, fa
    d = e = b - a
    for _ in range(maxiter):
        if (fb > 0) == (fc > 0):
            c, fc = a, fa
            d = e = b - a
        if abs(fc) < abs(fb):
            a, b, c = b, c, b
            fa, fb, fc = fb, fc, fb
        tol1 = 2.0 * rtol * abs(b) + 0.5 * xtol
        xm = 0.5 * (c - b)
        if abs(xm) <= tol1 or fb == 0.0:
            return b
        if abs(e) >= tol1 and abs(fa) > abs(fb):
            s = fb / fa
            if a == c:
                p = 2.0 * xm * s
                q = 1.0 - s
            else:
                q = fa / fc
                r = fb / fc
                p = s * (2.0 * xm * q * (q - r) - (b - a) * (r - 1.0))
                q = (q - 1.0) * (r - 1.0) * (s - 1.0)
            if p > 0:
                q = -q
            p = abs(p)
            if 2.0 * p < min(3.0 * xm * q - abs(tol1 * q), abs(e * q)):
                e = d
                d = p / q
            else:
                d = xm
                e = d
        else:
            d = xm
            e = d
        a, fa = b, fb
        b = b + d if abs(d) > tol1 else b + math.copysign(tol1, xm)
        fb = f(b)
    return b


_GL_CACHE = {}


def _gauss_legendre(n):
    if n not in _GL_CACHE:
        _GL_CACHE[n] = np.polynomial.legendre.leggauss(n)
    return _GL_CACHE[n]


def _adaptive_quad_vec(fun, breaks, rtol=1e-10, atol=0.0, max_intervals=50000, n=8):
    """Vectorised globally adaptive quadrature of fun over [breaks[0], breaks[-1]].

    fun(s) takes a 1-D array of abscissae (m,) and returns (npts, m) integrand values for
    npts independent integrands that share one interval partition.  Each interval is
    integrated with Gauss-Legendre n and 2n points; the 2n value is kept, |G2n - Gn| is the
    (pessimistic) error estimate.  Intervals are bisected until, for every integrand i,
    sum_j err_ij <= max(rtol |I_i|, atol, roundoff floor).  Returns (I, err) arrays.
    """
    xg1, wg1 = _gauss_legendre(n)
    xg2, wg2 = _gauss_legendre(2 * n)
    xnode = np.concatenate([xg1, xg2])

    def panels(A, B):
        mid = 0.5 * (A + B)
        hw = 0.5 * (B - A)
        s = (mid[:, None] + hw[:, None] * xnode[None, :]).reshape(-1)
        F = fun(s)
        F = F.reshape(F.shape[0], A.size, xnode.size)
        g1 = (F[:, :, :n] * wg1).sum(-1) * hw
        g2 = (F[:, :, n:] * wg2).sum(-1) * hw
        return g2, np.abs(g2 - g1), (np.abs(F[:, :, n:]) * wg2).sum(-1) * hw

    breaks = np.unique(np.asarray(breaks, dtype=float))
    A, B = breaks[:-1], breaks[1:]
    V, E, Vabs = panels(A, B)
    while True:
        I = V.sum(1)
        Err = E.sum(1)
        tol = np.maximum(np.maximum(rtol * np.abs(I), atol), 64 * _EPS * Vabs.sum(1))
        tol = np.maximum(tol, 1e-300)
        bad = Err > tol
        if not bad.any():
            return I, Err
        N = A.size
        if N >= max_intervals:
            import warnings
            warnings.warn("_adaptive_quad_vec: max_intervals reached (max rel err %.2e)"
                          % float(np.max(Err / np.maximum(np.abs(I), 1e-300))))
            return I, Err
        ratio = E[bad] / tol[bad, None]
        refine = (ratio > 0.5 / N).any(0)
        refine[np.argmax(ratio, axis=1)] = True
        idx = np.nonzero(refine)[0]
        Am, Bm = A[idx], B[idx]
        Mm = 0.5 * (Am + Bm)
        nA = np.concatenate([Am, Mm])
        nB = np.concatenate([Mm, Bm])
        nV, nE, nVa = panels(nA, nB)
        keep = ~refine
        A = np.concatenate([A[keep], nA])
        B = np.concatenate([B[keep], nB])
        V = np.concatenate([V[:, keep], nV], axis=1)
        E = np.concatenate([E[:, keep], nE], axis=1)
        Vabs = np.concatenate([Vabs[:, keep], nVa], axis=1)


def _log_scales(values, lo, hi):
    """Quantised (quarter-octave) positive scales from values, restricted to (lo, hi)."""
    v = np.abs(np.asarray(values, dtype=float).reshape(-1))
    v = v[np.isfinite(v) & (v > 0)]
    if v.size == 0:
        return np.zeros(0)
    q = np.unique(np.round(np.log2(v) * 4.0)) / 4.0
    s = 2.0 ** q
    return s[(s > lo) & (s < hi)]


def _periodic_gauss(u, var, period):
    """sum_m N(u - m*period; var), N(u; var) = exp(-u^2/(2 var))/sqrt(2 pi var).

    u: (npts, m) or (npts, 1); var: (1, m) variances (> 0) shared by all rows.  period = inf
    gives the single Gaussian.  Per column, the direct image sum (u reduced to [-P/2, P/2],
    images m = -1, 0, 1) is used when var/P^2 < 0.01 (omitted images < e^{-56} relative), the
    Poisson-dual (theta-function) series (1/P)[1 + 2 sum_m exp(-2 pi^2 m^2 var/P^2) cos(2 pi m u/P)]
    otherwise (truncated where the weight < e^{-44}); cos(m x) by the Chebyshev recurrence.
    """
    var = np.asarray(var, dtype=float)
    var = var.reshape(1, -1) if var.ndim < 2 else var
    u = np.asarray(u, dtype=float)
    u = np.broadcast_to(u, (u.shape[0], var.shape[1]))
    if not np.isfinite(period):
        return np.exp(-u * u / (2.0 * var)) / np.sqrt(2.0 * math.pi * var)
    P = float(period)
    out = np.empty(u.shape)
    r = (var / (P * P))[0]
    direct = r < 0.01
    if direct.all():
        cols = slice(None)
    else:
        cols = np.nonzero(direct)[0]
    if direct.any():
        ud = u[:, cols]
        vd = var[:, cols]
        w = ud - P * np.round(ud / P)
        i2v = -0.5 / vd
        acc = np.exp(w * w * i2v)
        wm = w - P
        acc += np.exp(wm * wm * i2v)
        wm = w + P
        acc += np.exp(wm * wm * i2v)
        out[:, cols] = acc / np.sqrt(2.0 * math.pi * vd)
    if not direct.all():
        cols = np.nonzero(~direct)[0]
        rd = r[cols][None, :]
        M = int(math.ceil(math.sqrt(44.0 / (2.0 * math.pi ** 2 * float(rd.min())))))
        c1 = np.cos((2.0 * math.pi / P) * u[:, cols])
        cprev = np.ones_like(c1)
        ccur = c1
        acc = 1.0 + 2.0 * np.exp(-2.0 * math.pi ** 2 * rd) * c1
        for m in range(2, M + 1):
            cnext = 2.0 * c1 * ccur - cprev
            cprev, ccur = ccur, cnext
            acc += (2.0 * np.exp(-2.0 * math.pi ** 2 * m * m * rd)) * ccur
        out[:, cols] = acc / P
    return out


# ---------------------------------------------------------------------------
# 3. Stationary Gaussian surface source
# ---------------------------------------------------------------------------

def gaussian_centre_semi_infinite(t, P, a, k, alpha):
    """Centre (r = 0, z = 0) temperature rise under q = P/(pi a^2) exp(-r^2/a^2) switched on at 0.

    dT(0,0,t) = P/(pi^{3/2} k a) arctan(2 sqrt(alpha t)/a); steady (t = inf) P/(2 sqrt(pi) k a).
    (Integral of the C&J sec. 10.2 instantaneous point source over the disc / time; steady
    value C&J sec. 10.5.)  a = 1/e radius.  t may be an array.
    """
    t = np.asarray(t, dtype=float)
    with np.errstate(invalid="ignore"):
        arg = np.where(np.isinf(t), np.inf, 2.0 * np.sqrt(np.maximum(alpha * t, 0.0)) / a)
    return _scalar_or_array(P / (math.pi ** 1.5 * k * a) * np.arctan(arg))


def gaussian_stationary(r, z, t, P, a, k, rho, c, rtol=1e-11):
    """Temperature rise at radius r, depth z (>= 0 or <= 0, only |z| matters) and time t under the
    Gaussian surface flux q = q0 exp(-r^2/a^2), q0 = P/(pi a^2), on a semi-infinite body.

    dT = int_0^t 2 q0 a^2 /(rho c sqrt(4 pi alpha tau)(a^2 + 4 alpha tau))
                 exp(-r^2/(a^2 + 4 alpha tau) - z^2/(4 alpha tau)) dtau     (ref. sec. 3.3)
    evaluated with s = sqrt(4 alpha tau) = a tan(phi):
    dT = q0 a/(k sqrt(pi)) int_0^Phi exp(-(r/a)^2 cos^2 phi - (z/a)^2 cot^2 phi) dphi,
    Phi = arctan(sqrt(4 alpha t)/a) (pi/2 for t = inf), a bounded smooth integrand (this
    removes the tau^{-1/2} behaviour at z = 0 and the essential zero at tau -> 0 for z > 0).
    Adaptive Gauss-Legendre, rtol 1e-11.  r, z arrays (broadcast), t scalar (may be inf).
    """
    r, z = np.broadcast_arrays(np.asarray(r, dtype=float), np.asarray(z, dtype=float))
    shape = r.shape
    rr = np.abs(r.reshape(-1)) / a
    zz = np.abs(z.reshape(-1)) / a
    alpha = k / (rho * c)
    if t <= 0.0:
        return _scalar_or_array(np.zeros(shape))
    Phi = 0.5 * math.pi if math.isinf(t) else math.atan(math.sqrt(4.0 * alpha * t) / a)
    q0 = P / (math.pi * a * a)
    out = np.empty(rr.size)
    for i0 in range(0, rr.size, 256):
        rc, zc = rr[i0:i0 + 256, None], zz[i0:i0 + 256, None]

        def fun(phi):
            cph = np.cos(phi)[None, :]
            sph = np.sin(phi)[None, :]
            with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
                cot2 = np.where(zc > 0, (cph / sph) ** 2, 0.0)
                return np.exp(-rc * rc * cph * cph - zc * zc * cot2)
        scales = np.concatenate([_log_scales(rc, 1e-3, 1e3), _log_scales(zc, 1e-3, 1e3)])
        br = [0.0, Phi] + list(np.linspace(0.0, Phi, 9))
        for s in np.unique(scales):
            for f in (0.25, 0.5, 1.0, 2.0, 4.0):
                ph = math.atan(f * s)
                if 0.0 < ph < Phi:
                    br.append(ph)
        I, _ = _adaptive_quad_vec(fun, br, rtol=rtol)
        out[i0:i0 + 256] = I
    return _scalar_or_array(q0 * a / (k * SQRT_PI) * out.reshape(shape))


def _parse_box_stationary(box):
    if isinstance(box, dict):
        vals = (box.get("Lx"), box.get("Ly"), box.get("Lz"))
    else:
        vals = tuple(box)
    return tuple(math.inf if v is None else float(v) for v in vals)


def _parse_box_moving(box):
    if isinstance(box, dict):
        vals = (box.get("x0", -math.inf), box.get("x1", math.inf), box.get("Ly"), box.get("Lz"))
    else:
        vals = tuple(box)
    out = []
    for i, v in enumerate(vals):
        if v is None:
            v = -math.inf if i == 0 else math.inf
        out.append(float(v))
    return tuple(out)


def _gauss_history(x, y, z, T, P, sigma, v, xc_now, alpha, rho_c, x0, x1, Ly, Lz, rtol, chunk=200):
    """(P/(rho c)) int_0^T Sx(tau) Sy(tau) Sz(tau) dtau with tau = u^2 (see moving_gaussian_box)."""
    x, y, z = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float),
                                  np.asarray(z, dtype=float))
    shape = x.shape
    xf, yf, zf = x.reshape(-1), y.reshape(-1), z.reshape(-1)
    out = np.zeros(xf.size)
    if T <= 0.0 or xf.size == 0:
        return _scalar_or_array(out.reshape(shape))
    s2 = sigma * sigma
    Px = 2.0 * (x1 - x0) if (np.isfinite(x0) and np.isfinite(x1)) else math.inf
    Py = 2.0 * Ly
    Pz = 2.0 * Lz
    UT = math.sqrt(T)
    if v > 0.0:  # keep (points x nodes) work arrays below ~5e6 entries
        chunk = max(8, min(chunk, int(5e6 / (24.0 * (min(T * v / sigma, 4000.0) + 60.0)))))
    for i0 in range(0, xf.size, chunk):
        xc_, yc_, zc_ = xf[i0:i0 + chunk, None], yf[i0:i0 + chunk, None], zf[i0:i0 + chunk, None]
        d0 = xc_ - xc_now          # x - xc(tau) = d0 + v tau
        e0 = None                  # x - (mirror of xc(tau)) = e0 - v tau
        if np.isfinite(x0):
            e0 = xc_ - 2.0 * x0 + xc_now
        elif np.isfinite(x1):
            e0 = xc_ - 2.0 * x1 + xc_now

        def fun(u):
            tau = (u * u)[None, :]
            var = s2 + 2.0 * alpha * tau
            Sx = _periodic_gauss(d0 + v * tau, var, Px)
            if e0 is not None:
                Sx = Sx + _periodic_gauss(e0 - v * tau, var, Px)
            Sy = _periodic_gauss(yc_, var, Py)
            Sz = 2.0 * _periodic_gauss(zc_, 2.0 * alpha * tau, Pz)
            return Sx * Sy * Sz * (2.0 * u[None, :])

        # breakpoints in u = sqrt(tau): geometric around the physical scales, plus a uniform
        # tau grid of step sigma/v (the source moves at most one sigma per interval)
        us = sigma / math.sqrt(2.0 * alpha)
        br = [0.0, UT]
        for kexp in range(-8, 40):
            ub = us * 2.0 ** (0.5 * kexp)
            if ub >= UT:
                break
            br.append(ub)
        lengths = [abs(zc_).reshape(-1) / math.sqrt(4.0 * alpha), abs(yc_).reshape(-1) / math.sqrt(2.0 * alpha)]
        for L in (Ly, Lz, x1 - x0):
            if np.isfinite(L):
                lengths.append(np.array([L / math.sqrt(2.0 * alpha)]))
        for s in _log_scales(np.concatenate(lengths), 1e-3 * us, UT):
            for f in (0.5, 1.0, 2.0):
                if f * s < UT:
                    br.append(f * s)
        if v > 0.0:
            dtau = sigma / v
            nt = int(T / dtau)
            if nt > 4000:
                nt = 4000
            if nt >= 1:
                br.extend(np.sqrt(np.linspace(0.0, T, nt + 1)))
        I, _ = _adaptive_quad_vec(fun, br, rtol=rtol)
        out[i0:i0 + chunk] = I
    return _scalar_or_array(P / rho_c * out.reshape(shape))


def gaussian_stationary_box(x, y, z, t, P, a, k, rho, c, box, rtol=1e-10):
    """Stationary Gaussian surface source q = P/(pi a^2) exp(-(x^2+y^2)/a^2) centred at x=y=0 on the
    face z = 0 of the adiabatic box 0<=x<=Lx, 0<=y<=Ly, -Lz<=z<=0, switched on at t = 0.

    box = (Lx, Ly, Lz) or {'Lx':..,'Ly':..,'Lz':..}; None/inf = unbounded in that direction.
    P is the power of the FULL beam (the quarter domain x,y >= 0 receives P/4); the planes
    x = 0 and y = 0 are symmetry planes.  Method of images (C&J sec. 10.10 ff.; here by factorised 1-D image sums): image centres
    x = 2 m Lx, y = 2 n Ly, depths 2 p Lz.  The image sum factorises:
        dT = (P/(rho c)) int_0^t Sx Sy Sz dtau,
        Sx = sum_m N(x - 2 m Lx; a^2/2 + 2 alpha tau), Sy likewise,
        Sz = 2 sum_p N(z - 2 p Lz; 2 alpha tau),   N(u; v) = exp(-u^2/2v)/sqrt(2 pi v);
    periodic sums use the Poisson-dual series when the Gaussian is wide.  Integrated in
    u = sqrt(tau) (removes the tau^{-1/2} singularity at z = 0), adaptive Gauss-Legendre.
    """
    Lx, Ly, Lz = _parse_box_stationary(box)
    alpha = k / (rho * c)
    sigma = a / math.sqrt(2.0)
    return _gauss_history(x, y, z, float(t), P, sigma, 0.0, 0.0, alpha, rho * c,
                          -Lx, Lx, Ly, Lz, rtol)


# ---------------------------------------------------------------------------
# 4. Moving sources
# ---------------------------------------------------------------------------

def moving_gaussian_box(x, y, z, t, P_abs, sigma, v, x_start, k, rho, c, box, t_on=0.0, rtol=1e-9):
    """Transient temperature rise from a moving Gaussian surface source in an adiabatic box.

    q(x,y,t) = P_abs/(2 pi sigma^2) exp(-((x - xs(t))^2 + y^2)/(2 sigma^2)) on z = 0 for t >= t_on,
    xs(t) = x_start + v (t - t_on) (motion in +x along y = 0).
    box = (x0, x1, Ly, Lz) or {'x0':..,'x1':..,'Ly':..,'Lz':..}: domain x0<=x<=x1, 0<=y<=Ly,
    -Lz<=z<=0, all faces adiabatic, y = 0 a symmetry plane (P_abs is the FULL beam power; the
    half domain y >= 0 receives P_abs/2).  None/inf (x0 = -inf) = unbounded.
    Method of images, factorised per direction (product of 1-D Green's functions; C&J ch. 10/14):
        dT = (P_abs/(rho c)) int_0^{t - t_on} Sx Sy Sz dtau,   tau = time since emission,
        Sx = sum_m [N(x - xs(t-tau) - m Px; s^2) + N(x - (2 x0 - xs(t-tau)) - m Px; s^2)],
             Px = 2 (x1 - x0), s^2 = sigma^2 + 2 alpha tau,
        Sy = sum_n N(y - 2 n Ly; s^2),  Sz = 2 sum_p N(z - 2 p Lz; 2 alpha tau).
    With an unbounded box this is the transient Eagar-Tsai solution.  A source centre outside
    [x0, x1] is folded back by the images (energy stays P_abs).  Vectorised over points,
    adaptive quadrature in u = sqrt(tau) to rtol (default 1e-9; verified ~1e-8 or better).
    """
    x0, x1, Ly, Lz = _parse_box_moving(box)
    alpha = k / (rho * c)
    T = float(t) - float(t_on)
    xc_now = x_start + v * T
    return _gauss_history(x, y, z, T, P_abs, sigma, float(v), xc_now, alpha, rho * c,
                          x0, x1, Ly, Lz, rtol)


def eagar_tsai(xi, y, z, P_abs, sigma, v, k, rho, c, rtol=1e-10):
    """Quasi-steady moving Gaussian (Eagar & Tsai 1983) on a semi-infinite body, v > 0.

    dT = P_abs/(pi rho c sqrt(4 pi alpha)) int_0^inf tau^{-1/2}/(2 alpha tau + sigma^2)
         exp(-[(xi + v tau)^2 + y^2]/(4 alpha tau + 2 sigma^2) - z^2/(4 alpha tau)) dtau
    (ref. sec. 3.3), xi = x - x_source.  Integrated in u = sqrt(tau) up to the tau beyond which
    the exponent exceeds its minimum by 45 (truncation < 1e-19 relative).  Vectorised.
    """
    if v <= 0.0:
        raise ValueError("eagar_tsai needs v > 0 (use gaussian_stationary for v = 0)")
    alpha = k / (rho * c)
    xi, y, z = np.broadcast_arrays(np.asarray(xi, dtype=float), np.asarray(y, dtype=float),
                                   np.asarray(z, dtype=float))
    s2 = sigma * sigma
    # upper limit: exponent E(tau) = [(xi+v tau)^2 + y^2]/(2(s2 + 2 alpha tau)) + z^2/(4 alpha tau)
    tau_g = np.geomspace(1e-6 * s2 / alpha, 1.0, 600)

    def expo(tau, xx, yy, zz):
        return ((xx + v * tau) ** 2 + yy ** 2) / (2.0 * (s2 + 2.0 * alpha * tau)) + zz ** 2 / (4.0 * alpha * tau)
    xf, yf, zf = xi.reshape(-1), y.reshape(-1), z.reshape(-1)
    Tend = 0.0
    for i0 in range(0, xf.size, 500):
        Eg = expo(tau_g[None, :], xf[i0:i0 + 500, None], yf[i0:i0 + 500, None], zf[i0:i0 + 500, None])
        imin = np.argmin(Eg, axis=1)
        Emin = Eg[np.arange(Eg.shape[0]), imin]
        for j in range(Eg.shape[0]):
            row = Eg[j]
            after = np.nonzero((np.arange(row.size) > imin[j]) & (row > Emin[j] + 45.0))[0]
            te = tau_g[after[0]] if after.size else tau_g[-1]
            Tend = max(Tend, te)
    res = _gauss_history(xf, yf, zf, Tend, P_abs, sigma, float(v), 0.0, alpha, rho * c,
                         -math.inf, math.inf, math.inf, math.inf, rtol)
    return _scalar_or_array(np.asarray(res).reshape(xi.shape))


def gaussian_truncated_fraction(Rt, w):
    """Power fraction of q = 2P/(pi w^2) exp(-2 r^2/w^2) (w = 1/e^2 radius) inside r <= Rt:
    1 - exp(-2 Rt^2/w^2) (ref. sec. 3.3)."""
    Rt = np.asarray(Rt, dtype=float)
    return _scalar_or_array(-np.expm1(-2.0 * Rt * Rt / (w * w)))


def rosenthal(xi, y, z, Q, v, k, alpha):
    """Rosenthal (1946) quasi-steady moving point source on a thick plate:
    dT = Q/(2 pi k R) exp(-v (xi + R)/(2 alpha)), R = sqrt(xi^2 + y^2 + z^2), xi = x - v t."""
    xi, y, z = (np.asarray(a_, dtype=float) for a_ in (xi, y, z))
    R = np.sqrt(xi * xi + y * y + z * z)
    with np.errstate(divide="ignore"):
        return _scalar_or_array(Q / (2.0 * math.pi * k * R) * np.exp(-v * (xi + R) / (2.0 * alpha)))


def rosenthal_tail_length(Q, k, dT):
    """Trailing isotherm length behind the source (xi < 0, y = z = 0): L = Q/(2 pi k dT) exactly."""
    return Q / (2.0 * math.pi * k * dT)


def rosenthal_front_length(Q, v, k, alpha, dT):
    """Leading isotherm length xi_f > 0: root of Q/(2 pi k xi) exp(-v xi/alpha) = dT (Brent in ln xi)."""
    C = math.log(Q / (2.0 * math.pi * k * dT))
    g = lambda lx: lx + v * math.exp(lx) / alpha - C
    lo = C - v * math.exp(C) / alpha - 1.0
    return math.exp(_brentq(g, lo, C, rtol=1e-16))


def rosenthal_width(Q, v, k, alpha, dT, full_output=False):
    """Exact maximum full width (= 2 x max radial extent = 2 x depth) of the Rosenthal isotherm dT.

    On the isotherm ln R + v(xi + R)/(2 alpha) = C = ln(Q/(2 pi k dT)); maximising
    rho^2 = R^2 - xi^2 gives xi = -R p/(1+p), p = v R/(2 alpha), hence
    ln R + p/(1+p) = C (solved by Brent) and width = 2 R sqrt(1 + 2p)/(1 + p).
    full_output=True returns (width, xi_at_max).
    """
    C = math.log(Q / (2.0 * math.pi * k * dT))

    def g(lr):
        p = v * math.exp(lr) / (2.0 * alpha)
        return lr + p / (1.0 + p) - C
    lr = _brentq(g, C - 1.0 - 1e-12, C + 1e-12, rtol=1e-16)
    R = math.exp(lr)
    p = v * R / (2.0 * alpha)
    W = 2.0 * R * math.sqrt(1.0 + 2.0 * p) / (1.0 + p)
    if full_output:
        return W, -R * p / (1.0 + p)
    return W


def rosenthal_width_asymptotic(Q, v, rho, c, dT):
    """High-Peclet Rosenthal width W ~ sqrt(8 Q/(pi e rho c v dT)) (ref. sec. 3.4)."""
    return math.sqrt(8.0 * Q / (math.pi * math.e * rho * c * v * dT))


# ---------------------------------------------------------------------------
# Isotherm metrics of a field f(x, y, z) -> dT
# ---------------------------------------------------------------------------

def _vec_bracket_root(g, lo, hi, glo, ghi, xtol, maxiter=200):
    """Vectorised safeguarded Illinois / bisection root of g (array -> array) on brackets [lo, hi]
    with g(lo) >= 0 > g(hi) (g may be +inf at lo).  Returns the root positions."""
    lo, hi, glo, ghi = (np.array(a_, dtype=float) for a_ in (lo, hi, glo, ghi))
    side = np.zeros(lo.shape, dtype=int)
    for it in range(maxiter):
        width = hi - lo
        if np.all(width <= xtol):
            break
        fin = np.isfinite(glo) & np.isfinite(ghi) & (glo != ghi)
        with np.errstate(invalid="ignore", divide="ignore"):
            xr = np.where(fin, (lo * ghi - hi * glo) / (ghi - glo), 0.5 * (lo + hi))
        bad = ~(xr > lo + 0.01 * width) | ~(xr < hi - 0.01 * width) | (it % 4 == 3)
        xr = np.where(bad, 0.5 * (lo + hi), xr)
        gr = np.asarray(g(xr), dtype=float)
        pos = gr >= 0
        # Illinois: halve the retained end's value when the same side is kept twice
        nlo = np.where(pos, xr, lo)
        nhi = np.where(pos, hi, xr)
        nglo = np.where(pos, gr, np.where(side == -1, 0.5 * glo, glo))
        nghi = np.where(pos, np.where(side == 1, 0.5 * ghi, ghi), gr)
        side = np.where(pos, 1, -1)
        done = width <= xtol
        lo, hi = np.where(done, lo, nlo), np.where(done, hi, nhi)
        glo, ghi = np.where(done, glo, nglo), np.where(done, ghi, nghi)
    return 0.5 * (lo + hi)


def _extent_along(f, dT, xs, direction, other, smax, rtol):
    """For each x in xs: sup s in [0, smax] with f >= dT along the y (direction='y', other = z)
    or -z (direction='z', other = y) line through (x, 0/other).  Assumes one crossing."""
    xs = np.asarray(xs, dtype=float)

    def g(s):
        s = np.asarray(s, dtype=float)
        if direction == "y":
            return np.asarray(f(xs, s, np.full_like(xs, other)), dtype=float) - dT
        return np.asarray(f(xs, np.full_like(xs, other), -s), dtype=float) - dT
    g0 = g(np.zeros_like(xs))
    gmax = g(np.full_like(xs, smax))
    res = np.zeros_like(xs)
    inside = g0 >= 0
    full = inside & (gmax >= 0)
    res[full] = smax
    act = inside & ~full
    if act.any():
        sel = np.nonzero(act)[0]

        def gs(s):
            full_s = np.zeros_like(xs)
            full_s[sel] = s
            return g(full_s)[sel]
        res[sel] = _vec_bracket_root(gs, np.zeros(sel.size), np.full(sel.size, smax),
                                     g0[sel], gmax[sel], xtol=rtol * smax)
    return res


def _maximise_extent(f, dT, x_range, direction, other, smax, n_scan, rtol, xtol):
    xa, xb = float(x_range[0]), float(x_range[1])
    xs = np.linspace(xa, xb, n_scan)
    if smax is None:  # grow the search limit until the isotherm is enclosed
        smax = 0.25 * (xb - xa)
        for _ in range(40):
            probe = (f(xs, np.full_like(xs, smax), np.full_like(xs, other)) if direction == "y"
                     else f(xs, np.full_like(xs, other), np.full_like(xs, -smax)))
            if not np.any(np.asarray(probe, dtype=float) >= dT):
                break
            smax *= 2.0
    smax = float(smax)
    ext = _extent_along(f, dT, xs, direction, other, smax, rtol)
    if not np.any(ext > 0):
        return 0.0, float("nan")
    span = xb - xa
    while True:
        i = int(np.argmax(ext))
        lo, hi = xs[max(i - 1, 0)], xs[min(i + 1, xs.size - 1)]
        if hi - lo <= max(xtol, 1e-7 * span):
            break
        xs = np.linspace(lo, hi, 9)
        ext = _extent_along(f, dT, xs, direction, other, smax, rtol)
    i = int(np.argmax(ext))
    best_x, best = xs[i], ext[i]
    if 0 < i < xs.size - 1:  # parabolic refinement of the maximum
        x3, e3 = xs[i - 1:i + 2], ext[i - 1:i + 2]
        den = (e3[0] - 2 * e3[1] + e3[2])
        if den < 0:
            xv = x3[1] + 0.5 * (x3[1] - x3[0]) * (e3[0] - e3[2]) / den
            ev = _extent_along(f, dT, np.array([xv]), direction, other, smax, rtol)[0]
            if ev > best:
                best_x, best = xv, ev
    return float(best), float(best_x)


def isotherm_width(f, dT, x_range, y_max=None, z=0.0, n_scan=41, rtol=1e-12, xtol=0.0, full_output=False):
    """Full isotherm width 2 max_x y*(x) on the surface z (default 0), y*(x) = sup{y in [0, y_max]:
    f(x, y, z) >= dT}, for a callable f(x, y, z) -> dT accepting numpy arrays (same shape).

    y*(x) is found by a vectorised bracketing root finder (assumes f decreases through dT once in
    y), and maximised over x by a scan of n_scan points in x_range followed by zooming and a
    parabolic step.  full_output=True returns (width, x_at_max).  A width equal to 2*y_max means
    the isotherm reaches y_max (e.g. a box wall).  y_max=None: start at span(x_range)/4 and double
    until f < dT there.  Root tolerance rtol*y_max.
    """
    w, xm = _maximise_extent(f, dT, x_range, "y", z, y_max, n_scan, rtol, xtol)
    return (2.0 * w, xm) if full_output else 2.0 * w


def isotherm_depth(f, dT, x_range, z_max=None, y=0.0, n_scan=41, rtol=1e-12, xtol=0.0, full_output=False):
    """Maximum isotherm depth max_x d*(x) in the plane y (default 0), d*(x) = sup{d in [0, z_max]:
    f(x, y, -d) >= dT} (z <= 0 is inside the body).  Same method as isotherm_width."""
    d, xm = _maximise_extent(f, dT, x_range, "z", y, z_max, n_scan, rtol, xtol)
    return (d, xm) if full_output else d


def isotherm_extent_x(f, dT, x_range, y=0.0, z=0.0, n_scan=201, rtol=1e-13):
    """Rear and front x of the region f(x, y, z) >= dT on the line (y, z) (default the centreline).

    f is sampled at n_scan points in x_range; the connected region around the sampled maximum is
    bracketed and both ends found by a bracketing root finder.  Returns (x_rear, x_front);
    an end that reaches x_range is returned as nan.  Length = x_front - x_rear.
    """
    xs = np.linspace(float(x_range[0]), float(x_range[1]), n_scan)
    with np.errstate(all="ignore"):
        fv = np.asarray(f(xs, np.full_like(xs, y), np.full_like(xs, z)), dtype=float) - dT
    fv = np.where(np.isnan(fv), -np.inf, fv)
    i = int(np.argmax(fv))
    if fv[i] < 0:
        return float("nan"), float("nan")
    j = i
    while j > 0 and fv[j - 1] >= 0:
        j -= 1
    m = i
    while m < xs.size - 1 and fv[m + 1] >= 0:
        m += 1
    span = xs[-1] - xs[0]

    def g(xx):
        xx = np.asarray(xx, dtype=float)
        with np.errstate(all="ignore"):
            return np.asarray(f(xx, np.full_like(xx, y), np.full_like(xx, z)), dtype=float) - dT
    if j == 0:
        rear = float("nan")
    else:  # g(xs[j]) >= 0 > g(xs[j-1]); write in the (lo: >=0, hi: <0) convention via reflection
        rear = float(_vec_bracket_root(lambda s: g(-s), np.array([-xs[j]]), np.array([-xs[j - 1]]),
                                       np.array([fv[j]]), np.array([fv[j - 1]]), rtol * span)[0]) * -1.0
    if m == xs.size - 1:
        front = float("nan")
    else:
        front = float(_vec_bracket_root(g, np.array([xs[m]]), np.array([xs[m + 1]]),
                                        np.array([fv[m]]), np.array([fv[m + 1]]), rtol * span)[0])
    return rear, front


# ---------------------------------------------------------------------------
# 5. Stefan / Neumann
# ---------------------------------------------------------------------------

def neumann_lambda(St):
    """One-phase Neumann (Stefan) melting constant: root of lambda e^{lambda^2} erf(lambda) = St/sqrt(pi),
    St = c_l (T_w - T_m)/L (Alexiades & Solomon 1993, sec. 2.2; C&J sec. 11.2).  Brent to 1e-16."""
    if St <= 0:
        if St == 0:
            return 0.0
        raise ValueError("St must be >= 0")
    rhs = St / SQRT_PI
    # work with ln: ln(lam) + lam^2 + ln(erf(lam)) = ln(rhs), monotone in lam
    g = lambda lam: math.log(lam) + lam * lam + math.log(math.erf(lam)) - math.log(rhs)
    lo = 0.5 * math.sqrt(St / 2.0) if St < 1 else 1e-3
    while g(lo) > 0:
        lo *= 0.5
    hi = max(2.0 * math.sqrt(St / 2.0), 1.0)
    while g(hi) < 0:
        hi *= 2.0
    return _brentq(g, lo, hi, rtol=1e-16)


def stefan_front(t, St, alpha_l):
    """One-phase Neumann melt-front position s(t) = 2 lambda sqrt(alpha_l t)."""
    lam = neumann_lambda(St)
    return _scalar_or_array(2.0 * lam * np.sqrt(alpha_l * np.asarray(t, dtype=float)))


def stefan_liquid_temperature(x, t, Tw, Tm, alpha_l, St):
    """One-phase Neumann liquid profile for 0 <= x <= s(t) (wall x = 0 held at Tw > Tm, solid at Tm):
    T = Tw - (Tw - Tm) erf(x/(2 sqrt(alpha_l t)))/erf(lambda); T = Tm for x > s(t)."""
    lam = neumann_lambda(St)
    x = np.asarray(x, dtype=float)
    eta = x / (2.0 * math.sqrt(alpha_l * t))
    T = Tw - (Tw - Tm) * _erf(eta) / math.erf(lam)
    return _scalar_or_array(np.where(eta <= lam, T, Tm))


def neumann_two_phase_lambda(Tw, Tm, Ti, L, k_s, k_l, c_s, alpha_s, alpha_l):
    """Two-phase Neumann solidification constant (solid 0<x<s, s = 2 lambda sqrt(alpha_s t)), root of
    e^{-l^2}/erf(l) - (k_l/k_s) nu (Ti - Tm)/(Tm - Tw) e^{-nu^2 l^2}/erfc(nu l) = l sqrt(pi) L/(c_s (Tm - Tw)),
    nu = sqrt(alpha_s/alpha_l) (C&J sec. 11.2; ref. sec. 3.5)."""
    nu = math.sqrt(alpha_s / alpha_l)
    A = (k_l / k_s) * nu * (Ti - Tm) / (Tm - Tw)
    B = SQRT_PI * L / (c_s * (Tm - Tw))

    def g(l):
        return math.exp(-l * l) / math.erf(l) - A * math.exp(-nu * nu * l * l) / math.erfc(nu * l) - B * l
    lo, hi = 1e-8, 1.0
    while g(hi) > 0:
        hi *= 2.0
    return _brentq(g, lo, hi, rtol=1e-16)


def apparent_heat_capacity(T, c, L, Tm, sigma_T):
    """Apparent heat capacity of an erf-smoothed melting range (ref. sec. 3.5):
    f_l = (1/2)[1 + erf((T - Tm)/(sqrt(2) sigma_T))],
    c_app = c + L/(sigma_T sqrt(2 pi)) exp(-(T - Tm)^2/(2 sigma_T^2))."""
    T = np.asarray(T, dtype=float)
    return _scalar_or_array(c + L / (sigma_T * math.sqrt(2.0 * math.pi))
                            * np.exp(-(T - Tm) ** 2 / (2.0 * sigma_T ** 2)))


def latent_fraction_within(nsigma):
    """Fraction of L released by c_app within Tm +- nsigma sigma_T: erf(nsigma/sqrt(2))."""
    return _scalar_or_array(_erf(np.asarray(nsigma, dtype=float) / math.sqrt(2.0)))


# ---------------------------------------------------------------------------
# 6. Lumped sphere, convection + radiation
# ---------------------------------------------------------------------------

def sphere_convection_theta(t, h, rho, c, R):
    """Lumped sphere, convection only: (T - Tinf)/(T0 - Tinf) = exp(-3 h t/(rho c R))
    (rho c V dT/dt = -h A (T - Tinf), V/A = R/3; Incropera sec. 5.1-5.3)."""
    return _scalar_or_array(np.exp(-3.0 * h * np.asarray(t, dtype=float) / (rho * c * R)))


def _rad_F(T, Tinf):
    """Antiderivative of 1/(T^4 - Tinf^4) shifted by a constant, cancellation-free:
    F(T) = (1/(4 a^3)) [ln|(T-a)/(T+a)| - 2 arctan(T/a)] + pi/(4 a^3)  (a = Tinf, T > 0)
         = -(1/T^3) sum_k (a/T)^{4k}/(4k+3)   for a/T < 0.5 (series), -1/(3T^3) for a = 0."""
    T = float(T)
    a = float(Tinf)
    u = a / T
    if u < 0.5:
        s, term, kk = 0.0, 1.0, 0
        u4 = u ** 4
        while True:
            add = term / (4 * kk + 3)
            s += add
            if add < 1e-18 * s:
                break
            term *= u4
            kk += 1
        return -s / T ** 3
    return (math.log(abs((T - a) / (T + a))) - 2.0 * math.atan(T / a) + math.pi) / (4.0 * a ** 3)


def sphere_radiation_time(T, T0, Tinf, eps, rho, c, R):
    """Lumped sphere, radiation only: time to go from T0 to T,
    t(T) = [F(T0) - F(T)]/K, K = 3 eps sigma_SB/(rho c R),
    F(T) = (1/(4 Tinf^3)) [ln((T - Tinf)/(T + Tinf)) - 2 arctan(T/Tinf)]   (ref. sec. 3.6),
    evaluated in a cancellation-free form (series for Tinf/T < 0.5); Tinf = 0 gives
    t = (1/(3K)) (1/T^3 - 1/T0^3).  T may be an array."""
    K = 3.0 * eps * SIGMA_SB / (rho * c * R)
    F0 = _rad_F(T0, Tinf)
    Tarr = np.asarray(T, dtype=float)
    out = np.array([(F0 - _rad_F(Ti, Tinf)) / K for Ti in Tarr.reshape(-1)]).reshape(Tarr.shape)
    return _scalar_or_array(out)


def sphere_radiation_temperature(t, T0, Tinf, eps, rho, c, R):
    """Inverse of sphere_radiation_time: T(t) between Tinf and T0, by Brent's method on
    t(T) - t (relative accuracy ~1e-15 in T).  Tinf = 0 is the closed form
    T = T0 (1 + 3 K T0^3 t)^{-1/3}.  t may be an array."""
    tarr = np.asarray(t, dtype=float)
    res = []
    for ti in tarr.reshape(-1):
        if ti <= 0.0 or T0 == Tinf:
            res.append(float(T0))
            continue
        g = lambda T: sphere_radiation_time(T, T0, Tinf, eps, rho, c, R) - ti
        lo, hi = (Tinf, T0) if T0 > Tinf else (T0, Tinf)
        # t(T) diverges at Tinf; step inward from Tinf until the bracket holds
        d = 1e-3 * abs(T0 - Tinf)
        end = Tinf + math.copysign(d, T0 - Tinf)
        while end != Tinf and g(end) < 0:
            d *= 1e-3
            end = Tinf + math.copysign(d, T0 - Tinf)
        if end == Tinf:  # T - Tinf is below the resolution of a double
            res.append(float(Tinf))
            continue
        a_, b_ = (end, T0) if T0 > Tinf else (T0, end)
        res.append(_brentq(g, a_, b_, rtol=1e-16))
    out = np.array(res).reshape(tarr.shape)
    return _scalar_or_array(out)


def _rkf45(fun, t0, y0, t_eval, rtol=1e-12, atol=1e-12):
    """Own scalar adaptive Runge-Kutta-Fehlberg 4(5) (local extrapolation), lands on t_eval."""
    a2, a3, a4, a5, a6 = 1 / 4, (3 / 32, 9 / 32), (1932 / 2197, -7200 / 2197, 7296 / 2197), \
        (439 / 216, -8.0, 3680 / 513, -845 / 4104), (-8 / 27, 2.0, -3544 / 2565, 1859 / 4104, -11 / 40)
    b5 = (16 / 135, 0.0, 6656 / 12825, 28561 / 56430, -9 / 50, 2 / 55)
    b4 = (25 / 216, 0.0, 1408 / 2565, 2197 / 4104, -1 / 5, 0.0)
    out = []
    t, y = t0, y0
    hstep = None
    for te in t_eval:
        if hstep is None:
            hstep = 1e-4 * (te - t0) if te > t0 else 1e-6
        while t < te:
            hh = min(hstep, te - t)
            k1 = fun(t, y)
            k2 = fun(t + hh / 4, y + hh * a2 * k1)
            k3 = fun(t + 3 * hh / 8, y + hh * (a3[0] * k1 + a3[1] * k2))
            k4 = fun(t + 12 * hh / 13, y + hh * (a4[0] * k1 + a4[1] * k2 + a4[2] * k3))
            k5 = fun(t + hh, y + hh * (a5[0] * k1 + a5[1] * k2 + a5[2] * k3 + a5[3] * k4))
            k6 = fun(t + hh / 2, y + hh * (a6[0] * k1 + a6[1] * k2 + a6[2] * k3 + a6[3] * k4 + a6[4] * k5))
            ks = (k1, k2, k3, k4, k5, k6)
            y5 = y + hh * sum(b * kk for b, kk in zip(b5, ks))
            y4 = y + hh * sum(b * kk for b, kk in zip(b4, ks))
            err = abs(y5 - y4) / (atol + rtol * max(abs(y), abs(y5)))
            if err <= 1.0:
                t, y = t + hh, y5
                fac = 5.0 if err == 0 else min(5.0, 0.9 * err ** -0.2)
            else:
                fac = max(0.1, 0.9 * err ** -0.25)
            if hh == hstep or err > 1.0:
                hstep = hh * fac
        out.append(y)
    return np.array(out)


def sphere_mixed_temperature(t, T0, Tinf, h, eps, rho, c, R, method="auto", rtol=1e-12):
    """Lumped sphere with convection + radiation:
    rho c (R/3) dT/dt = -h (T - Tinf) - eps sigma_SB (T^4 - Tinf^4)   (ref. sec. 3.6).

    method: 'auto' = scipy solve_ivp DOP853 (rtol 1e-12, atol 1e-12 K) if scipy is available,
    else 'rkf45' (own adaptive Runge-Kutta-Fehlberg, same tolerances); 'quad' = independent
    oracle: t(T) = (rho c R/3) int_T^T0 dT'/(h (T'-Tinf) + eps sigma (T'^4 - Tinf^4)) by adaptive
    Gauss-Legendre in w = ln|T' - Tinf|, inverted with Brent.  t scalar or array (>= 0).
    """
    tarr = np.asarray(t, dtype=float)
    tf = tarr.reshape(-1)
    C = rho * c * R / 3.0

    def rhs(_t, T):
        return -(h * (T - Tinf) + eps * SIGMA_SB * (T ** 4 - Tinf ** 4)) / C
    if method == "auto":
        method = "dop853" if HAVE_SCIPY else "rkf45"
    if method in ("dop853", "rkf45"):
        order = np.argsort(tf)
        ts = tf[order]
        if method == "dop853":
            sol = _spi.solve_ivp(rhs, (0.0, float(ts[-1]) if ts[-1] > 0 else 1e-300), [float(T0)],
                                 method="DOP853", t_eval=ts, rtol=rtol, atol=1e-12, dense_output=False)
            ys = sol.y[0]
        else:
            ys = _rkf45(lambda tt, yy: rhs(tt, yy), 0.0, float(T0), ts, rtol=rtol, atol=1e-12)
        out = np.empty_like(tf)
        out[order] = ys
        return _scalar_or_array(out.reshape(tarr.shape))
    if method != "quad":
        raise ValueError("unknown method %r" % method)
    sgn = 1.0 if T0 >= Tinf else -1.0

    def time_of(T):
        if T == T0:
            return 0.0
        w0, w1 = math.log(abs(T - Tinf)), math.log(abs(T0 - Tinf))

        def fun(w):
            Tp = Tinf + sgn * np.exp(w)
            return (1.0 / (h + eps * SIGMA_SB * (Tp + Tinf) * (Tp * Tp + Tinf * Tinf)))[None, :]
        I, _ = _adaptive_quad_vec(fun, np.linspace(w0, w1, 5), rtol=1e-15)
        return C * float(I[0])
    res = []
    for ti in tf:
        if ti <= 0.0 or T0 == Tinf:
            res.append(float(T0))
            continue
        d = 1e-3 * abs(T0 - Tinf)
        while Tinf + sgn * d != Tinf and time_of(Tinf + sgn * d) < ti:
            d *= 1e-3
        if Tinf + sgn * d == Tinf:  # T - Tinf is below the resolution of a double
            res.append(float(Tinf))
            continue
        a_, b_ = sorted((Tinf + sgn * d, float(T0)))
        res.append(_brentq(lambda T: time_of(T) - ti, a_, b_, rtol=1e-16))
    return _scalar_or_array(np.array(res).reshape(tarr.shape))


__all__ = [
    "ierfc", "semi_infinite_flux", "semi_infinite_step",
    "slab_dirichlet", "slab_convection", "slab_convection_roots", "slab_convection_coefficients",
    "gaussian_centre_semi_infinite", "gaussian_stationary", "gaussian_stationary_box",
    "moving_gaussian_box", "eagar_tsai", "rosenthal", "rosenthal_tail_length",
    "rosenthal_front_length", "rosenthal_width", "rosenthal_width_asymptotic",
    "isotherm_width", "isotherm_depth", "isotherm_extent_x",
    "gaussian_truncated_fraction", "apparent_heat_capacity", "latent_fraction_within",
    "neumann_lambda", "stefan_front", "stefan_liquid_temperature", "neumann_two_phase_lambda",
    "sphere_convection_theta", "sphere_radiation_time", "sphere_radiation_temperature",
    "sphere_mixed_temperature", "observed_order", "convergence_fit", "ObservedOrder",
    "SIGMA_SB", "HAVE_SCIPY",
]
