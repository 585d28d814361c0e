"""Case c: a stationary Gaussian surface flux; the centre temperature in time."""

import csv
import math
import os

import numpy as np

import hotm_analytic as A
from hotm_inputs import render_template, refinement_series
from hotm_results import read_material_points

NAME = "c_stationary_gaussian"

K, RHO, C = 20.0, 8000.0, 500.0          # W/(m K), kg/m^3, J/(kg K)
ALPHA = K / (RHO * C)                    # 5e-6 m^2/s
P = 4.0                                  # W, the whole beam (the quarter domain takes P/4)
A_1E = 50.0e-6                           # m, 1/e radius a of q = q0 exp(-r^2/a^2)
W = math.sqrt(2.0) * A_1E                # m, the 1/e^2 radius HOTM's "Beam Radius" takes
BOX = (180.0e-6, 180.0e-6, 100.0e-6)     # m, quarter box [0, Lx] x [0, Ly] x [-Lz, 0]: 3.6 a beyond the axis
T0 = 300.0
T_END = 1.0e-3
TIMES = (2.0e-4, 5.0e-4, 1.0e-3)         # s, where the centre temperature is compared
GAMMA = 4.0
H_COARSE = 20.0e-6 / math.sqrt(2.0)     # m: 14.1, 10, 7.1 um in CI
STEPS_COARSE = 140                       # BDF2 steps at H_COARSE; dt is proportional to h

DESCRIPTION = f"""\
A Gaussian beam of power P = {P:g} W, absorptivity 1 and 1/e radius a = {A_1E * 1e6:g} um (HOTM's "Beam Radius"
w = sqrt(2) a, the 1/e^2 radius; "Path Type" Stationary) heats the top face z = 0 of the quarter box
[0, {BOX[0] * 1e6:g}] x [0, {BOX[1] * 1e6:g}] x [-{BOX[2] * 1e6:g}, 0] um whose corner x = y = z = 0 is on the beam axis,
so the symmetry planes x = 0 and y = 0 are adiabatic faces and the box receives P / 4. All faces are adiabatic;
constant properties, T0 = {T0:g} K. The exact solution for this box (the point-source Green's function integrated
over the Gaussian and over time, with image sources for the faces x = Lx, y = Ly, z = -Lz) is
`hotm_analytic.gaussian_stationary_box`. Compared: the temperature rise at the beam centre (a probe 0.02 h
inside the corner: the LME field there, from HOTM's "Probes" output) at t = {", ".join(f"{t * 1e3:g}" for t in TIMES)} ms,
and the surface value at the beam centre (a probe exactly at the corner, clamped onto the body) at {T_END * 1e3:g} ms.
For scale, the centre rise of the unbounded half-space is P / (pi^1.5 k a) arctan(2 sqrt(alpha t) / a)
(C&J sec. 10.5). LME locality gamma = {GAMMA:g} (see the justification)."""

PARAMETERS = {
    "k, rho, c": f"{K:g} W/(m K), {RHO:g} kg/m^3, {C:g} J/(kg K) (alpha = {ALPHA:g} m^2/s)",
    "beam": f"P = {P:g} W, A = 1, a = {A_1E * 1e6:g} um (w = {W * 1e6:.2f} um), truncation 3 w",
    "box": f"{BOX[0] * 1e6:g} x {BOX[1] * 1e6:g} x {BOX[2] * 1e6:g} um (quarter)",
    "time integrator": f"BDF2, steps = 10 round({STEPS_COARSE // 10} * {H_COARSE * 1e6:.3g} um / h) to {T_END * 1e3:g} ms",
    "Meshfree Gamma": f"{GAMMA:g}",
}

JUSTIFICATION = """\
Tolerance 1% at the finest CI resolution h = 7.1 um (a / h = 7), at times from 0.2 ms, when the diffusion length
sqrt(alpha t) = 32 um is more than 3 h; earlier times (the first steps, where the rise grows like sqrt(t) and the
peak is under-resolved) are in the plot, not asserted. Measured (2026-12-22, with the variationally consistent
correction, the default), at 14.1 / 10 / 7.1 um: centre rise at 0.2 ms 1.39% / 0.026% / 0.041%, at 0.5 ms 1.75% /
0.40% / 0.23%, at 1 ms 1.74% / 0.47% / 0.25%; `rise_l2_1ms`, the volume-weighted L2 error of the whole field at
1 ms, 0.85% / 0.42% / 0.18%, pairwise orders 2.04 and 2.47, least squares 2.25, asserted >= 1.8. The time error is negligible: four
times more steps changed these errors by less than 0.01% (of the rise; measured on the earlier box below). The centre value is a point value at a
corner of an unstructured mesh, where three boundary faces meet and the surface load is lumped to the nodes by
their tributary areas: it scatters from mesh to mesh (at 14.1 um it is 1.5%; with the variationally consistent
correction 1.7%, while a mesh of 14.1 um built from a size that differs in the last bit, and so with other
divisions, gave 1.8% and one of 10 um 0.55%), so its order is
reported, not asserted. Box: the beam's 1/e radius a = 50 um, the box reaches 3.6 a beyond the axis. The image
sum reflects the part of the beam beyond x = Lx and y = Ly back into the box, while HOTM's box does not receive
it; with the earlier box of 120 um (2.4 a) that part was 0.14% of the power, concentrated near the far edges,
and it left an error floor: the field L2 went 1.34%, 0.57%, 0.38%, 0.21%, 0.15% from 20 to 5 um (orders 1.1 to 2.5,
least squares 1.6 on the CI meshes); at 3.6 a it is 2e-6 of the power. gamma = 4: at the default gamma = 1.8 the
wider LME supports (cut-off 2.8 h) smear the peak of a source only 5 h wide: the measured centre errors at h = 10
um (earlier box, no integration correction) were -3.9%, -1.3%, -0.4% at 0.1, 0.3, 1 ms with gamma = 1.8 against
-0.6%, +0.6%, +0.8% with gamma = 4 (which also costs a fifth: fewer support nodes per point)."""


def resolutions(level):
    return refinement_series(H_COARSE, level)


def _eps(h):
    return 0.02 * h


def write_input(h, run_dir, path):
    steps = 10 * int(round(STEPS_COARSE * H_COARSE / h / 10))  # a multiple of 10: the compared times are steps
    e = _eps(h)
    render_template(os.path.join(os.path.dirname(__file__), "input.xml.in"), path,
                    LOWER=[0.0, 0.0, -BOX[2]], UPPER=[BOX[0], BOX[1], 0.0], H=h, RHO=RHO, C=C, K=K, T0=T0,
                    POWER=P, W=W, FINAL_TIME=T_END, DT=T_END / steps, RUN_DIR=run_dir, PROBES=[e, e, -e, 0.0, 0.0, 0.0],
                    GAMMA=GAMMA)


def evaluate(run_dir, h):
    every = list(csv.DictReader(open(os.path.join(run_dir, "centre.csv"))))
    rows = [r for r in every if r["probe"] == "0"]
    # Probe 1 sits exactly on the beam axis at the surface, the corner x = y = z = 0 of the box: clamped onto the
    # body, it reads the surface value (no offset inside).
    surface = [r for r in every if r["probe"] == "1"]
    ts = np.array([float(r["time_s"]) for r in rows])
    rise = np.array([float(r["temperature_K"]) for r in rows]) - T0
    if not np.all(np.isfinite(rise)):
        raise RuntimeError("the centre probe has no value (NaN): is it inside the box?")
    e = _eps(h)
    tt = np.linspace(ts[1], ts[-1], 60)
    profile = dict(x=ts * 1e3, y=rise, x_ref=tt * 1e3,
                   y_ref=np.array([float(A.gaussian_stationary_box(e, e, -e, t, P, A_1E, K, RHO, C, BOX)) for t in tt]),
                   xlabel="time (ms)", ylabel="centre T - T0 (K)", title="beam-centre temperature rise",
                   label="HOTM probe (LME field)", label_ref="exact (quarter box, images)")
    out = []
    for k, tq in enumerate(TIMES):
        i = int(np.argmin(np.abs(ts - tq)))
        if abs(ts[i] - tq) > 1e-6 * tq:
            raise RuntimeError(f"no probe output at t = {tq} s (nearest {ts[i]} s)")
        ref = float(A.gaussian_stationary_box(e, e, -e, ts[i], P, A_1E, K, RHO, C, BOX))
        q = dict(quantity=f"centre_rise_{tq * 1e3:g}ms", value=float(rise[i]), reference=ref, tolerance=0.01,
                 min_order=None)
        if k == len(TIMES) - 1:
            q["profile"] = profile
        out.append(q)
    last = surface[-1]
    if abs(float(last["time_s"]) - T_END) > 1e-9 * T_END:
        raise RuntimeError(f"last surface probe output at {last['time_s']} s, expected {T_END} s")
    out.append(dict(quantity=f"surface_centre_rise_{T_END * 1e3:g}ms", value=float(last["temperature_K"]) - T0,
                    reference=float(A.gaussian_stationary_box(0.0, 0.0, 0.0, T_END, P, A_1E, K, RHO, C, BOX)),
                    tolerance=0.01, min_order=None))
    # The field at the end: volume-weighted L2 norm of the rise over all material points.
    mp = read_material_points(run_dir, -1, fields=["temperature", "volume"])
    if abs(mp["time"] - T_END) > 1e-9 * T_END:
        raise RuntimeError(f"last snapshot at t = {mp['time']} s, expected {T_END} s")
    X, V = mp["position"], mp["volume"]
    sim = mp["temperature"] - T0
    ref = np.array([float(A.gaussian_stationary_box(x[0], x[1], x[2], T_END, P, A_1E, K, RHO, C, BOX)) for x in X])
    l2 = lambda f: math.sqrt(float(np.sum(V * f * f)))
    out.append(dict(quantity=f"rise_l2_{T_END * 1e3:g}ms", value=l2(sim), reference=l2(ref),
                    rel_error=l2(sim - ref) / l2(ref), tolerance=0.01, min_order=1.8))
    return out
