"""Case d: a Gaussian source moving over a thick plate: melt-isotherm width and tail length."""

import csv
import math
import os

import numpy as np

import hotm_analytic as A
from hotm_inputs import render_template, refinement_series

NAME = "d_moving_gaussian"

K, RHO, C = 20.0, 8000.0, 500.0           # W/(m K), kg/m^3, J/(kg K)
ALPHA = K / (RHO * C)
P = 5.0                                   # W absorbed, the whole beam (the half box takes P / 2)
SIGMA = 20.0e-6                           # m: q = P / (2 pi sigma^2) exp(-r^2 / (2 sigma^2)); w = 2 sigma
W = 2.0 * SIGMA
V, X_START = 0.4, 90.0e-6                 # m/s, m: 4.5 sigma from the face x = 0
BOX = (0.0, 380.0e-6, 70.0e-6, 70.0e-6)  # x0, x1, Ly, Lz: [x0, x1] x [0, Ly] x [-Lz, 0]; x1 4.5 sigma ahead at T_END
T0, DT_ISO = 300.0, 500.0                 # K: initial temperature, isotherm T0 + DT_ISO compared
T_END = 0.5e-3                            # s: the beam is at X_START + V T_END = 290 um
GAMMA = 4.0
H_COARSE = 10.0e-6
STEPS_COARSE = 100
DX_LINE, DX_GRID, DY_GRID = 1.0e-6, 2.5e-6, 2.0e-6    # probe spacings (m)
X_LINE = (150.0e-6, 315.0e-6)
X_GRID, Y_GRID = (200.0e-6, 315.0e-6), 60.0e-6
POOL_TOLERANCE = 0.005                     # the melt-pool measures at the finest h (see the justification)
POOL_ORDER = {"pool_depth": 1.0}           # the one measure that converges monotonically
SECTION = 10.0e-6                          # m: the track's sections (melt_pool_track.csv)

DESCRIPTION = f"""\
A Gaussian beam (absorbed power P = {P:g} W, sigma = {SIGMA * 1e6:g} um, i.e. w = {W * 1e6:g} um) starts at x = {X_START * 1e6:g} um
and moves at {V:g} m/s along the symmetry plane y = 0 of the half box [{BOX[0] * 1e6:g}, {BOX[1] * 1e6:g}] x [0, {BOX[2] * 1e6:g}] x
[-{BOX[3] * 1e6:g}, 0] um (all faces adiabatic; constant properties; T0 = {T0:g} K). At t = {T_END * 1e3:g} ms the isotherm
T0 + {DT_ISO:g} K is measured on the top surface: its width (twice the largest y it reaches) and its tail length
(from the beam centre back to where it crosses the centreline). The reference is the exact transient solution
for this box (the moving Gaussian's Green's function with image sources for the faces; Eagar & Tsai 1983 in the
limit of an unbounded body: `hotm_analytic.moving_gaussian_box`), sampled at the same probe points and the
isotherm extracted by the same interpolation as HOTM's probes (the LME field), so that the sampling error cancels.
For context the report also gives the quasi-steady values of the unbounded body (Eagar-Tsai) and of the
Rosenthal point source with the same power. LME locality gamma = {GAMMA:g}."""

PARAMETERS = {
    "k, rho, c": f"{K:g} W/(m K), {RHO:g} kg/m^3, {C:g} J/(kg K)",
    "beam": f"P = {P:g} W absorbed, sigma = {SIGMA * 1e6:g} um, {V:g} m/s from x = {X_START * 1e6:g} um",
    "isotherm": f"T0 + {DT_ISO:g} K at t = {T_END * 1e3:g} ms",
    "time": f"BDF2, steps = round({STEPS_COARSE} * {H_COARSE * 1e6:g} um / h)",
    "probes": f"centreline every {DX_LINE * 1e6:g} um; surface grid {DX_GRID * 1e6:g} x {DY_GRID * 1e6:g} um",
    "Meshfree Gamma": f"{GAMMA:g}",
}

JUSTIFICATION = """\
Tolerance 1% for both at the finest CI resolution h = 5 um (sigma / h = 4). Measured over 20, 14.1, 10, 7.1, 5 um:
width 2.9%, 0.83%, 0.015%, 0.17%, 0.007%; tail length 4.9%, 4.5%, 3.0%, 1.3%, 0.56%. The tail converges at about
second order once resolved (pairwise orders 2.5 and 2.4 below 10 um) but is the slow quantity: along the rear
centreline the isotherm is crossed at a shallow angle (dT/dx = 7 K/um), so a field error of 1% there moves the
crossing by 0.7 um; the centreline is also an edge of the half body (the symmetry plane meets the top face),
where the LME is one-dimensional; meshing the full width (the centreline inside the face) reduced the tail error
at 10 um only from 3.0% to 2.2%. That is why the CI level goes down to 5 um. The width converges fast but not
monotonically (unstructured meshes), so no order is asserted for either; gamma = 4 as in case c.
(The figures above are from an earlier version of the case, see below.)
What this case found, and is fixed (2026-12-16), through `surface_rise_rms`, the RMS error of the rise over all
surface probes (centreline and grid): it was 7.7%, 6.1%, 5.1% at 10, 7.1, 5 um (order 0.6). Two causes:
(1) the box then ended 30 um (1.5 sigma) ahead of the beam's final position and the beam started 2 sigma from the
other end: 6.5% of the beam missed the body in HOTM, while the image-source reference reflects the part beyond an
adiabatic face back into the box (at x = 265 um the reference read 1033 K of rise, 678 K for a long box, HOTM
783 K). The box now reaches 4.5 sigma beyond both beam ends. (2) BDF2 steps took the loads averaged over
[t_n, t_n+1], i.e. at t_n+1/2, an O(dt) lag of the moving source (the field too hot behind the beam); BDF2 steps
now average over [t_n+1 - dt/2, t_n+1 + dt/2] (docs/thermal.md). Now (the variationally consistent correction, the
default): surface RMS 3.2%, 1.26%, 0.69% at 10, 7.1, 5 um, least-squares order 2.23, asserted at 1% and order
>= 1.8; width 0.48%, 0.18%, 0.13%; tail 1.8%, 0.41%, 0.24%. The width and tail are still not order-asserted: they
are interpolated crossings of an isotherm whose errors change by mesh-to-mesh scatter (pairwise orders 2.9/0.75
for the width, 4.3/1.5 for the tail).
Melt-pool measures (the "Melt Pool" list with Isotherm Temperature T0 + 500 K and Symmetry Planes {y = 0}, read
from time_history.csv and melt_pool_track.csv at 0.5 ms): pool length, width, depth, molten volume, and the
track's widest and deepest sections, against the exact isotherm (`exact_pool`: root-finding on the exact field;
the pool grows all along, its exact width and depth 50 us earlier are 0.2% and 0.7% smaller, so the track's widest
and deepest sections are the final pool's). Tolerance 0.5% at h = 5 um for each, the accuracy HOTM states for them
(docs/analysis.md): the measures locate the isotherm of the LME field to round-off (unit_tests/analysis), so their
error is the field's, which at 5 um is 0.1-0.3% here (the probe-interpolated width above: 0.13%, the surface
field 0.69% RMS of the rise, whose gradient at the isotherm is steep), plus the sampling of the isotherm's extreme
between lines, second order (since removed for the pool by the extreme refinement, docs/analysis.md). Measured
(2026-12-22, 1 rank, with the refinement; signed) at 10 / 7.1 / 5 um: length +0.084% / -0.031% / -0.11%, width
+0.45% / +0.26% / -0.083%, depth -0.56% / -0.44% / -0.060%, volume -0.67% / -0.22% / -0.19%, track width +0.11% /
-0.037% / +0.017%, track depth +0.20% / -0.13% / -0.23% (before the refinement: length -0.87% / -0.031% / -0.35%,
width +0.11% / -0.11% / -0.15%, depth -0.84% / -0.51% / -0.33%). Only the depth converges monotonically (least
squares 3.2, 1.36 before): its order is asserted >= 1 (the line sampling is second order, the field's point values
first order at worst); the others change sign or scatter from mesh to mesh at the level of the field's own error, so their orders are reported, not asserted."""


# ---- the exact isotherm T0 + DT_ISO at T_END, for the melt-pool measures ("Melt Pool", mirrored in y = 0) ----
_POOL = None


def _rise(x, y, z):
    x, y, z = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float), np.asarray(z, float))
    r = A.moving_gaussian_box(x.ravel(), y.ravel(), z.ravel(), T_END, P, SIGMA, V, X_START, K, RHO, C, BOX)
    return np.asarray(r, float).reshape(x.shape)


def _roots(f, a, b, level):
    """Vectorised Illinois on f(a) >= level > f(b) (elementwise) to round-off."""
    a, b = np.array(a, float), np.array(b, float)
    fa, fb = f(a) - level, f(b) - level
    if not (np.all(fa >= 0) and np.all(fb < 0)):
        raise RuntimeError("isotherm root not bracketed")
    side = np.zeros(a.shape)
    m = a
    for _ in range(80):
        m = a + fa * (b - a) / (fa - fb)
        fm = f(m) - level
        up = fm >= 0
        a, fa, b, fb = np.where(up, m, a), np.where(up, fm, fa), np.where(up, b, m), np.where(up, fb, fm)
        fb = np.where(up & (side == 1), 0.5 * fb, fb)
        fa = np.where(~up & (side == -1), 0.5 * fa, fa)
        side = np.where(up, 1, -1)
        if np.all(np.abs(fm) < 1e-11 * level) or np.all(np.abs(b - a) < 1e-13):
            break
    return m


def _golden_max(g, lo, hi, tol=1e-9):
    r = (math.sqrt(5.0) - 1.0) / 2.0
    a, b = lo, hi
    x1, x2 = b - r * (b - a), a + r * (b - a)
    f1, f2 = g(x1), g(x2)
    while b - a > tol:
        if f1 < f2:
            a, x1, f1 = x1, x2, f2
            x2 = a + r * (b - a)
            f2 = g(x2)
        else:
            b, x2, f2 = x2, x1, f1
            x1 = b - r * (b - a)
            f1 = g(x1)
    return max(f1, f2)


def exact_pool():
    """(length, width, depth, volume) of the whole pool {T - T0 >= DT_ISO} at T_END (the half box mirrored in
    y = 0), from the exact field by root-finding: length from the rear to the front crossing of the surface
    centreline (the extremes lie there: 1 and 3 um below it the crossings are inside), width twice the largest y
    of the surface isotherm, depth the deepest crossing in the plane y = 0, volume twice the integral of the depth
    over the surface pool (Gauss-Legendre 12 x 8 in x and in u, y = y*(x)(1 - u^2), which removes the square-root
    edge; 20 x 12 changes it by 4e-6 relative)."""
    global _POOL
    if _POOL is not None:
        return _POOL
    lvl = DT_ISO
    beam = X_START + V * T_END
    f = lambda x: _rise(x, 0.0, 0.0)  # noqa: E731
    xr = float(_roots(f, [beam], [BOX[0] + 1e-6], lvl)[0])
    xf = float(_roots(f, [beam], [BOX[1] - 1e-6], lvl)[0])
    ystar = lambda x: _roots(lambda y: _rise(x, y, 0.0 * y), np.zeros(np.shape(x)),  # noqa: E731
                             np.full(np.shape(x), 0.99 * BOX[2]), lvl)
    zstar = lambda x, y: _roots(lambda z: _rise(x, y, z), np.zeros(np.shape(x)),  # noqa: E731
                                np.full(np.shape(x), -0.99 * BOX[3]), lvl)
    half = _golden_max(lambda x: float(ystar(np.array([x]))[0]), xr + 1e-6, xf - 1e-6)
    depth = _golden_max(lambda x: -float(zstar(np.array([x]), np.array([0.0]))[0]), xr + 1e-6, xf - 1e-6)
    gx, wx = np.polynomial.legendre.leggauss(12)
    gu, wu = np.polynomial.legendre.leggauss(8)
    X = 0.5 * (xf + xr) + 0.5 * (xf - xr) * gx
    Y = ystar(X)
    U, WU = 0.5 * (gu + 1.0), 0.5 * wu
    Z = -zstar(np.repeat(X, len(U)), (Y[:, None] * (1.0 - U[None, :] ** 2)).ravel()).reshape(len(X), len(U))
    area = np.sum(Z * (2.0 * Y[:, None] * U[None, :]) * WU[None, :], axis=1)
    volume = 2.0 * 0.5 * (xf - xr) * float(np.sum(wx * area))
    _POOL = (xf - xr, 2.0 * half, depth, volume)
    return _POOL


def _melt_pool_rows(run_dir):
    rows = list(csv.DictReader(open(os.path.join(run_dir, "time_history.csv"))))
    last = rows[-1]
    if abs(float(last["time_s"]) - T_END) > 1e-9 * T_END:
        raise RuntimeError(f"last time_history row at {last['time_s']} s, expected {T_END} s")
    length, width, depth, volume = exact_pool()
    out = []
    for name, col, ref in (("pool_length", "melt_pool_length_m", length), ("pool_width", "melt_pool_width_m", width),
                           ("pool_depth", "melt_pool_depth_m", depth), ("molten_volume", "molten_volume_m3", volume)):
        out.append(dict(quantity=name, value=float(last[col]), reference=ref, tolerance=POOL_TOLERANCE,
                        min_order=POOL_ORDER.get(name)))
    # The track (the union of the pools): its widest and deepest sections. The pool grows all along (its exact
    # width and depth 50 us earlier are smaller), so the union's largest width and depth are the final pool's.
    track = list(csv.DictReader(open(os.path.join(run_dir, "melt_pool_track.csv"))))
    out.append(dict(quantity="track_max_width", value=max(float(r["width_m"]) for r in track), reference=width,
                    tolerance=POOL_TOLERANCE, min_order=POOL_ORDER.get("track_max_width")))
    out.append(dict(quantity="track_max_depth", value=max(float(r["depth_m"]) for r in track), reference=depth,
                    tolerance=POOL_TOLERANCE, min_order=POOL_ORDER.get("track_max_depth")))
    return out


def resolutions(level):
    return refinement_series(H_COARSE, level)


def _probes(h):
    e = 0.02 * h
    line = [(x, e, -e) for x in np.arange(X_LINE[0], X_LINE[1] + 1e-12, DX_LINE)]
    grid = [(x, y, -e) for x in np.arange(X_GRID[0], X_GRID[1] + 1e-12, DX_GRID)
            for y in np.arange(e, Y_GRID + 1e-12, DY_GRID)]
    return line, grid


def write_input(h, run_dir, path):
    line, grid = _probes(h)
    pts = [float(c) for p in line + grid for c in p]
    render_template(os.path.join(os.path.dirname(__file__), "input.xml.in"), path,
                    LOWER=[BOX[0], 0.0, -BOX[3]], UPPER=[BOX[1], BOX[2], 0.0], H=h, RHO=RHO, C=C, K=K, T0=T0,
                    POWER=P, W=W, PATH=[X_START, 0.0, 0.0, X_START + V * 1.0, 0.0, 0.0], SPEED=[V],
                    FINAL_TIME=T_END, DT=T_END / int(round(STEPS_COARSE * H_COARSE / h)), RUN_DIR=run_dir,
                    PROBES=pts, GAMMA=GAMMA, T_ISO=T0 + DT_ISO, SECTION=SECTION)


def _crossing(x, f, level, rear=True):
    """Where f (sampled at increasing x) crosses level: the rear-most (first) or front-most (last) crossing."""
    above = np.nonzero(f >= level)[0]
    if len(above) == 0:
        return math.nan
    i = above[0] if rear else above[-1]
    j = i - 1 if rear else i + 1
    if j < 0 or j >= len(x):
        return math.nan
    return float(x[j] + (level - f[j]) * (x[i] - x[j]) / (f[i] - f[j]))


def _metrics(line_x, line_t, grid_x, grid_y, grid_t):
    beam = X_START + V * T_END
    tail = beam - _crossing(line_x, line_t, DT_ISO, rear=True)
    half = []
    for xv in np.unique(grid_x):
        m = grid_x == xv
        ys, ts = grid_y[m], grid_t[m]
        if ts[0] < DT_ISO:
            continue
        below = np.nonzero(ts < DT_ISO)[0]
        if len(below) == 0:
            return tail, math.nan
        j = below[0]
        half.append(ys[j - 1] + (ts[j - 1] - DT_ISO) * (ys[j] - ys[j - 1]) / (ts[j - 1] - ts[j]))
    if len(half) < 3:
        return tail, math.nan
    half = np.array(half)
    k = int(np.argmax(half))
    if 0 < k < len(half) - 1:  # parabola through the three samples around the largest
        a, b, c = half[k - 1], half[k], half[k + 1]
        den = a - 2 * b + c
        top = b - 0.125 * (a - c) ** 2 / den if den < 0 else b
    else:
        top = half[k]
    return tail, 2.0 * float(top)


def evaluate(run_dir, h):
    rows = list(csv.DictReader(open(os.path.join(run_dir, "surface.csv"))))
    tmax = max(float(r["time_s"]) for r in rows)
    if abs(tmax - T_END) > 1e-9 * T_END:
        raise RuntimeError(f"last probe output at {tmax} s, expected {T_END} s")
    rows = [r for r in rows if float(r["time_s"]) == tmax]
    line, grid = _probes(h)
    nl = len(line)
    sim = np.array([float(r["temperature_K"]) for r in sorted(rows, key=lambda r: int(r["probe"]))]) - T0
    if not np.all(np.isfinite(sim)):
        raise RuntimeError("a probe has no value (NaN)")
    pts = np.array(line + grid)
    ref = A.moving_gaussian_box(pts[:, 0], pts[:, 1], pts[:, 2], T_END, P, SIGMA, V, X_START, K, RHO, C,
                                (BOX[0], BOX[1], BOX[2], BOX[3]))
    lx = pts[:nl, 0]
    gx, gy = pts[nl:, 0], pts[nl:, 1]
    tail_s, width_s = _metrics(lx, sim[:nl], gx, gy, sim[nl:])
    tail_r, width_r = _metrics(lx, ref[:nl], gx, gy, ref[nl:])
    profile = dict(x=lx * 1e6, y=sim[:nl], x_ref=lx * 1e6, y_ref=ref[:nl], xlabel="x on the centreline (um)",
                   ylabel="T - T0 (K)", title=f"surface centreline at t = {T_END * 1e3:g} ms",
                   label="HOTM probes (LME field)", label_ref="exact (half box, images)")
    return [dict(quantity="isotherm_width", value=width_s, reference=width_r, tolerance=0.01, min_order=None,
                 profile=profile),
            dict(quantity="tail_length", value=tail_s, reference=tail_r, tolerance=0.01, min_order=None),
            # The field itself: RMS over every probe (centreline and surface grid) of the rise.
            *_melt_pool_rows(run_dir),
            dict(quantity="surface_rise_rms", value=float(np.sqrt(np.mean(sim ** 2))),
                 reference=float(np.sqrt(np.mean(ref ** 2))),
                 rel_error=float(np.sqrt(np.mean((sim - ref) ** 2) / np.mean(ref ** 2))), tolerance=0.01,
                 min_order=1.8)]
