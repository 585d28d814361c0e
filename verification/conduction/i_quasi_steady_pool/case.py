"""Case i: the quasi-steady melt pool of a Gaussian source moving over a thick plate (Eagar-Tsai, Rosenthal)."""

import csv
import math
import os

import numpy as np

import hotm_analytic as A
from hotm_inputs import render_template

NAME = "i_quasi_steady_pool"

K, RHO, C = 20.0, 8000.0, 500.0           # W/(m K), kg/m^3, J/(kg K): alpha = 5e-6 m^2/s
ALPHA = K / (RHO * C)
P = 5.0                                   # W absorbed, the whole beam (the half plate takes P / 2)
SIGMA = 10.0e-6                           # m: q = P / (2 pi sigma^2) exp(-r^2 / (2 sigma^2)); w = 2 sigma
W = 2.0 * SIGMA
V = 1.0                                   # m/s: alpha / v = 5 um, v sigma / alpha = 2
X_START, TRAVEL, AHEAD = 40.0e-6, 240.0e-6, 40.0e-6   # m: start 4 sigma from x = 0, end 4 sigma from x = x1
BOX = (0.0, X_START + TRAVEL + AHEAD, 75.0e-6, 75.0e-6)   # x0, x1, Ly, Lz: [x0, x1] x [0, Ly] x [-Lz, 0]
T_END = TRAVEL / V
T0, DT_ISO = 300.0, 500.0                 # K: initial temperature, isotherm T0 + DT_ISO measured
GAMMA = 4.0
# Graded Box: h within FINE_DISTANCE of the track line (the pool's half width and depth are 25 and 20 um), growing
# by GROWTH per element beyond, at most H_MAX.
FINE_DISTANCE, GROWTH, H_MAX = 30.0e-6, 1.3, 20.0e-6
STEP_OVER_H = 0.25                        # v dt = h / 4
TOLERANCE_CI, TOLERANCE_LONG = 0.01, 0.005
H_CI = (10.0e-6, 10.0e-6 / math.sqrt(2.0), 5.0e-6)
H_LONG = (5.0e-6 / math.sqrt(2.0), 2.5e-6)
MIN_ORDER = 1.0
WINDOW = 2.0 * SIGMA                      # m of travel: the pool's means over the last steps (see JUSTIFICATION)

DESCRIPTION = f"""\
The quasi-steady melt pool of a Gaussian surface source (absorbed power P = {P:g} W, sigma = {SIGMA * 1e6:g} um,
w = {W * 1e6:g} um) moving at v = {V:g} m/s over a thick plate of constant properties (k = {K:g} W/(m K),
alpha = {ALPHA:g} m^2/s; Peclet number v sigma / alpha = {V * SIGMA / ALPHA:g}), compared with the exact quasi-steady
isotherm T0 + {DT_ISO:g} K of a semi-infinite body (Eagar & Tsai 1983, `hotm_analytic.eagar_tsai`, the
verification reference's sec. 3.3; Rosenthal's point source, sec. 3.4, is its sigma -> 0 limit). HOTM runs the half
plate [{BOX[0] * 1e6:g}, {BOX[1] * 1e6:g}] x [0, {BOX[2] * 1e6:g}] x [-{BOX[3] * 1e6:g}, 0] um (adiabatic faces, the
beam on the symmetry plane y = 0, `Symmetry Planes {{y = 0}}`) from T0 = {T0:g} K while the beam travels
{TRAVEL * 1e6:g} um, and reports at t = {T_END * 1e6:g} us the pool's length, width and depth (the "Melt Pool"
list's sub-cell measures, time_history.csv) and the molten volume. The exact values are found by root-finding on
the exact field (`exact_pool`). Graded Box: h within {FINE_DISTANCE * 1e6:g} um of the track line, growth
{GROWTH:g}, at most {H_MAX * 1e6:g} um."""

PARAMETERS = {
    "k, rho, c": f"{K:g} W/(m K), {RHO:g} kg/m^3, {C:g} J/(kg K)",
    "beam": f"P = {P:g} W absorbed, sigma = {SIGMA * 1e6:g} um, {V:g} m/s from x = {X_START * 1e6:g} um",
    "isotherm": f"T0 + {DT_ISO:g} K at t = {T_END * 1e6:g} us",
    "time": f"BDF2, v dt = {STEP_OVER_H:g} h",
    "mesh": f"graded Box, h up to {FINE_DISTANCE * 1e6:g} um from the track, growth {GROWTH:g}, at most {H_MAX * 1e6:g} um",
    "Meshfree Gamma": f"{GAMMA:g}",
}

JUSTIFICATION = """\
**Domain and symmetry plane.** The beam moves on y = 0, so the pool is symmetric in that plane and the half plate
y >= 0 with an adiabatic face there is exact (`Symmetry Planes {y = 0}` makes the measures report the whole pool).
The other faces are adiabatic too, where the reference body is unbounded, and the run starts from T0 where the
reference is quasi-steady. Both modelling errors are computed, not estimated: `modelling_error()` evaluates the
exact transient solution of this finite box (images for every face, `moving_gaussian_box`) at t = 240 us and
measures its pool the same way as the quasi-steady one. The box was chosen with it: the travel of 240 um (48
alpha / v) is long enough that the start's transient has left the tail (200 um: length -1.2e-3), and 75 um in y
and z keep the heat reflected by the faces out of the pool (60 x 60 um and a travel of 300 um: length +3.3e-3,
width +2.7e-4); with 75 x 75 um and 240 um the box's pool differs from the quasi-steady one by +1.6e-5 (length),
+1.0e-5 (width), +2.0e-5 (depth), +1.3e-4 (volume), far below the tolerances. The beam starts and ends 4 sigma from the
x faces (3.2e-5 of its power beyond them at the ends of the path, none in the pool's time window).
**Tolerances.** 0.5% at the finest long resolution (h = 2.5 um, sigma / h = 4, depth / h = 8): the accuracy issue 20
requires of every melt-pool measure, the one docs/analysis.md states. 1% at h = 5 um (sigma / h = 2, a pool 4 h
deep): the accuracy issue 20 found the solver itself reaching on such problems ("all within 1% of the exact
values"); the measures add only the second-order sampling of the isotherm's extremes.
**Orders.** >= 1 asserted for each measure: the field's point values converge at first order at least (second
in the bulk), the line sampling at second order; the margin below the expected second order is room for the
mesh-to-mesh scatter of unstructured meshes.
**Measured, and why the case is long only.** Relative errors at h = 10, 7.1, 5 um, 1 rank, 2026-12-22, with
the line selection of docs/analysis.md (points and surface nodes compared separately, margin 1 h), at the last
step: length +2.8%, +0.69%, +0.16%; width +2.6%, -0.51%, -0.016%; depth -0.55%, -1.19%, -1.20%; volume -3.6%,
-2.4%, -1.7%. The depth's "divergence" (before: -0.55%, -1.19%, -1.38%) had two causes, both measured at 5 um
with 1491 probes on y = 0 (1 um apart along x, 0.2 um in z) read at every step: (1) the measure missed the
field's deepest point at some steps (by up to 0.86%): the surface nodes of the face y = 0, whose estimates are the
full reach, excluded the points' lines, and the linear estimates of the others varied by more than the 0.25 h
margin; fixed (the measure now follows the probes' isotherm to 0.14%). (2) The field's own pool oscillates as
the beam passes the mesh: the isotherm's bottom ripples with the mesh, the deepest point stays on one ripple for
a few steps and jumps to the next, so the depth of one step lies anywhere in [-1.20%, -0.42%] over the last
20 um of travel at 5 um ([-1.74%, -0.83%] at 7.1 um, [-3.5%, -0.55%] at 10 um), and the last step at 5 um is at
the low end. The `_mean` rows are the means over the last 20 um of travel (2 sigma, 9 to 17 steps, several
periods of the oscillation; the box's exact pool at t = 220 us differs from the quasi-steady one by -3.3e-4 (length),
+8.8e-6 (width), +9.3e-6 (depth), -9.5e-5 (volume), so
the window adds no modelling error above the tolerances): length +1.38%, +0.78%, +0.10%; width -0.44%, -0.74%,
-0.27%; depth -1.76%, -1.13%, -0.74% (pairwise orders 1.28, 1.22); volume -4.7%, -2.7%, -1.7% (1.49 over the
series). So the depth converges in the mean at the order asserted; the width's mean does not decrease
monotonically (order 0.68 < 1: fails) and the volume is 1.7% low at 5 um (fails 1%): the thermal layer ahead of
the beam is alpha / v = 5 um thick, one element at h = 5 um, and these meshes are not yet in the asymptotic
range, which starts where that layer has a few elements. At the long level's 3.5 um (1 rank, 2026-12-22, run
alone): last step length -0.050%, width -0.21%, depth -0.47%, volume -1.04%; means length -0.11%, width -0.23%,
depth -0.36%, volume -1.06%. At 2.5 um: last step -0.155%, -0.19%, -0.29%, -0.73%; means -0.21%, -0.17%,
-0.28%, -0.74%. Over the five meshes the depth's mean converges (-1.76%, -1.13%, -0.74%, -0.36%, -0.28%,
least-squares order 1.39), the last step's depth too but not monotonically (order 0.65: fails >= 1); the
volume at order 1.34 (mean) / 1.16 (last) but 0.73% at 2.5 um (fails 0.5%); the width's mean at order 0.87
(fails), the length's mean changes sign. Measured with single runs (not the driver), 1 rank. What was excluded before: (1) the reference (Eagar-Tsai at sigma = 0.3 um gives Rosenthal's width,
2 x depth and length to 1e-4; the box's exact transient differs by 2e-5, above); (2) the time step (v dt = h / 4
at h = 10 um divided by 4 moved the length by +3.4%, the depth by +0.1%); (3) the grading (a uniform 7.1 um mesh
gave the depth -1.2%); (4) the symmetry plane (the full width at 7.1 um: depth -1.6%). Cost at 5 um: 15,854 points,
192 steps, 20 s on 1 rank."""

_POOL = {}


def resolutions(level):
    return list(H_CI) + (list(H_LONG) if level == "long" else [])


def _root(g, lo, hi):
    """Vectorised root of g (>= 0 at lo, < 0 at hi, elementwise) to 1e-12 of the bracket."""
    return A._vec_bracket_root(g, lo, hi, g(lo), g(hi), xtol=1e-12 * float(np.max(hi)))


def _pool_of(rise, x_beam, dT, lo, hi):
    """(length, width, depth, volume) of the whole pool {rise >= dT} of a field rise(x, y, z) (x along the scan,
    the beam at x_beam on y = 0), mirrored in y = 0. The extremes: length on the surface centreline, width on the
    surface, depth in the plane y = 0 (the plane of the beam: the field is even in y and decreases away from it);
    volume twice the integral of the depth over the surface pool (Gauss-Legendre 16 x 10 in x and in u,
    y = y*(x)(1 - u^2), which removes the square-root edge)."""
    rear, front = A.isotherm_extent_x(rise, dT, (x_beam + lo, x_beam + hi), n_scan=401)
    width = A.isotherm_width(rise, dT, (rear, front))
    depth = A.isotherm_depth(rise, dT, (rear, front))
    gx, wx = np.polynomial.legendre.leggauss(16)
    gu, wu = np.polynomial.legendre.leggauss(10)
    X = 0.5 * (front + rear) + 0.5 * (front - rear) * gx
    Y = _root(lambda y: rise(X, y, 0.0 * y) - dT, np.zeros_like(X), np.full_like(X, 0.75 * width))
    U, WU = 0.5 * (gu + 1.0), 0.5 * wu
    XX = np.repeat(X, len(U))
    YY = (Y[:, None] * (1.0 - U[None, :] ** 2)).ravel()
    Z = _root(lambda d: rise(XX, YY, -d) - dT, np.zeros_like(XX), np.full_like(XX, 1.5 * depth)).reshape(len(X), len(U))
    area = np.sum(Z * (2.0 * Y[:, None] * U[None, :]) * WU[None, :], axis=1)
    volume = 2.0 * 0.5 * (front - rear) * float(np.sum(wx * area))
    return front - rear, width, depth, volume


def exact_pool():
    """The quasi-steady pool of the semi-infinite body (Eagar-Tsai), in the beam's frame."""
    if "qs" not in _POOL:
        rise = lambda x, y, z: A.eagar_tsai(x, y, z, P, SIGMA, V, K, RHO, C)  # noqa: E731
        _POOL["qs"] = _pool_of(rise, 0.0, DT_ISO, -2.5 * A.rosenthal_tail_length(P, K, DT_ISO), 10.0 * SIGMA)
    return _POOL["qs"]


def modelling_error():
    """Relative differences (length, width, depth, volume) between the exact pool of HOTM's problem (this finite
    adiabatic box, started from T0: `moving_gaussian_box`) at T_END and the quasi-steady one."""
    beam = X_START + TRAVEL
    rise = lambda x, y, z: A.moving_gaussian_box(x, y, z, T_END, P, SIGMA, V, X_START, K, RHO, C, BOX)  # noqa: E731
    box = _pool_of(rise, beam, DT_ISO, BOX[0] + 1e-6 - beam, BOX[1] - 1e-6 - beam)
    return [(b - q) / q for b, q in zip(box, exact_pool())]


def write_input(h, run_dir, path):
    steps = int(round(TRAVEL / (STEP_OVER_H * h)))
    render_template(os.path.join(os.path.dirname(__file__), "input.xml.in"), path,
                    LOWER=[BOX[0], 0.0, -BOX[3]], UPPER=[BOX[1], BOX[2], 0.0], H=h, H_MAX=max(H_MAX, h),
                    FINE_DISTANCE=FINE_DISTANCE, GROWTH=GROWTH, RHO=RHO, C=C, K=K, T0=T0, POWER=P, W=W,
                    PATH=[X_START, 0.0, 0.0, X_START + V * 1.0, 0.0, 0.0], SPEED=[V], FINAL_TIME=T_END,
                    DT=T_END / steps, RUN_DIR=run_dir, GAMMA=GAMMA, T_ISO=T0 + DT_ISO)


def evaluate(run_dir, h):
    rows = list(csv.DictReader(open(os.path.join(run_dir, "time_history.csv"))))
    last = rows[-1]
    if abs(float(last["time_s"]) - T_END) > 1e-9 * T_END:
        raise RuntimeError(f"last time_history row at {last['time_s']} s, expected {T_END} s")
    tol = TOLERANCE_LONG if h < min(H_CI) * (1 - 1e-9) else TOLERANCE_CI
    length, width, depth, volume = exact_pool()
    # The discrete pool oscillates as the beam passes the mesh (the isotherm's bottom ripples with it): one step
    # samples that oscillation, the mean over the last WINDOW of travel (several of its periods) estimates the
    # discrete quasi-steady pool.
    t = np.array([float(r["time_s"]) for r in rows])
    win = t >= T_END - WINDOW / V - 1e-9 * T_END
    out = []
    for name, col, ref in (("pool_length", "melt_pool_length_m", length), ("pool_width", "melt_pool_width_m", width),
                           ("pool_depth", "melt_pool_depth_m", depth), ("molten_volume", "molten_volume_m3", volume)):
        out.append(dict(quantity=name, value=float(last[col]), reference=ref, tolerance=tol, min_order=MIN_ORDER))
        mean = float(np.mean([float(r[col]) for r, w in zip(rows, win) if w]))
        out.append(dict(quantity=name + "_mean", value=mean, reference=ref, tolerance=tol, min_order=MIN_ORDER))
    return out
