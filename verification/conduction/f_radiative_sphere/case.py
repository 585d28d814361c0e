"""Case f: a lumped sphere cooling by radiation (closed-form t(T), inverted by hotm_analytic)."""

import os

import numpy as np

import hotm_analytic as A
from hotm_inputs import hotm_parameter_allowed, render_template
from hotm_results import read_material_points, read_time_history, snapshots

NAME = "f_radiative_sphere"

R = 25.0e-6                       # m
K, RHO, C = 50.0, 8000.0, 500.0   # W/(m K), kg/m^3, J/(kg K)
EPS, T_AMB, T0 = 0.4, 300.0, 2000.0
SIGMA = 5.670374419e-8
T_END = 20.0e-3                   # s; the mean temperature drops by about 180 K
CHECKS = (0.25, 0.5, 1.0)         # comparison times as fractions of T_END (written snapshots)
H_RAD = 4.0 * EPS * SIGMA * T0 ** 3   # linearised radiative heat transfer coefficient at T0
BIOT = H_RAD * R / K                  # with the radius; h R / (3 k) is 3 times smaller
GAMMA = 4.0                           # LME locality (default 1.8); see the justification

DESCRIPTION = f"""\
A ball of radius R = {R * 1e6:g} um ("Sphere" geometry, nodes on the sphere), initially at T0 = {T0:g} K, radiates
to surroundings at {T_AMB:g} K with emissivity {EPS:g} ("Radiation" on every surface node); nothing else. Its
conductivity is high enough for the ball to stay isothermal (Bi = 4 eps sigma T0^3 R / k = {BIOT:.1e}; the
temperature spread inside is about 0.06 K), so the mean temperature follows the lumped balance
rho c (R/3) dT/dt = -eps sigma (T^4 - T_amb^4), whose solution t(T) is closed-form
(`hotm_analytic.sphere_radiation_temperature(t, T0, T_amb, eps, rho, c, R)` inverts it).

- `mean_drop_<t>`: value = T0 - (mass-weighted mean of the material-point temperatures) at t = 5, 10 and 20
  ms, reference = T0 - T_exact(t). The drop, not T itself, is compared: its relative error is the relative
  error of the cooling rate (that of T would be about 20 times smaller here).
- `area_to_volume` (informational): A_h / V_h of the discrete ball (A_h from the radiated power at t = 0, V_h
  the sum of the material-point volumes) against 3/R: the polyhedral ball is what converges at second order.
- `drop_vs_discrete_lumped_20ms` (informational): the drop against the lumped solution with the discrete
  ball's R_h = 3 V_h / A_h instead of R: what is left is time integration and the internal temperature spread.

Time integration: BDF2, dt proportional to h (40 steps at h = R/4)."""

PARAMETERS = {
    "R": f"{R * 1e6:g} um",
    "k, rho, c": f"{K:g} W/(m K), {RHO:g} kg/m^3, {C:g} J/(kg K)",
    "emissivity, T_ambient, T0": f"{EPS:g}, {T_AMB:g} K, {T0:g} K",
    "Biot number 4 eps sigma T0^3 R / k": f"{BIOT:.2e}",
    "final time": f"{T_END:g} s, compared at 5, 10, 20 ms",
    "time integrator": "BDF2, steps = 4 round(2.5 n) for h = R / n (40 at R/4)",
    "linear / Newton tolerance": "CG 1e-13, Newton 1e-11",
    "Meshfree Gamma": f"{GAMMA:g} (default 1.8)",
}

JUSTIFICATION = """\
Tolerance 1% on each drop at the finest CI resolution h = R/6 = 4.2 um, where 0.39% (5 ms) and 0.36% (20 ms)
are measured. That error is the discrete ball's: its area-to-volume ratio is 0.45% too large at R/6
(`area_to_volume`), and against the lumped solution for the discrete ball (`drop_vs_discrete_lumped_20ms`) the
drop agrees to 1.1e-4. A wrong radiation law, emissivity, area or lumped capacity would show as an error of a
percent or more; 1% leaves room for a different Gmsh version's ball. Minimum order 1.6 on each drop: the drops follow the polyhedral ball's
A/V, which converges at second order in h/R; the mesh unit test of the same generated ball accepts its observed
order in [1.6, 2.4], i.e. a margin of 0.4 for the higher-order terms of a coarse polyhedral ball, and the same
margin is used here. All CI resolutions R/3 ... R/6 are asserted (R/3 was left out before because its order to R/4,
1.70, was below the 1.8 asserted then: a threshold set by the measurement, now replaced by the one above). Measured
(2026-12-22, 1 and 2 ranks identical to 2e-14) at R/3, R/4, R/5, R/6: drop at 5 ms 1.37%, 0.84%, 0.54%, 0.39%
(pairwise orders 1.72, 1.93, 1.84; least squares 1.83), at 20 ms 1.28%, 0.78%, 0.51%, 0.36% (1.83); the ball's
A/V 1.58%, 0.96%, 0.62%, 0.45% (1.82): the drops follow it. What remains besides the geometry: the
BDF2 time error (dt proportional to h; its first step is backward Euler), 6.8e-4, 3.0e-4, 1.2e-4 of the drop at
5, 10, 20 ms for R/4 (against dt/4), and the internal temperature spread (0.06-0.08 K, Bi = 3.6e-4), which slows
the cooling by about 5e-5 (measured by changing k) and is why `drop_vs_discrete_lumped_20ms` levels off near
7e-5 at the long level. The LME locality Gamma = 4 instead of the default 1.8 cuts the support from 74 to 26
nodes per point and the thermal step by 4.5x; the drops change by 1e-6 relative (checked at R/5), since the
ball is isothermal to 4e-5."""


def resolutions(level):
    ns = [3, 4, 5, 6] + ([7, 8, 10] if level == "long" else [])
    return [R / n for n in ns]


def steps(h):
    n = int(round(R / h))
    return 4 * int(2.5 * n + 0.5)


def write_input(h, run_dir, path):
    if not hotm_parameter_allowed("Time Integrator", "BDF2"):
        raise RuntimeError("this case needs the Thermal Solver's 'Time Integrator' = 'BDF2' (not in this hotm)")
    n = steps(h)
    render_template(os.path.join(os.path.dirname(__file__), "input.xml.in"), path,
                    RADIUS=R, H=h, GAMMA=GAMMA, RHO=RHO, C=C, K=K, T0=T0, EMISSIVITY=EPS, T_AMBIENT=T_AMB,
                    INTEGRATOR="BDF2",
                    FINAL_TIME=T_END, DT=T_END / n, OUTPUT_STEPS=n // 4, RUN_DIR=run_dir)


def _exact(t, radius=R):
    return float(A.sphere_radiation_temperature(t, T0, T_AMB, EPS, RHO, C, radius))


def evaluate(run_dir, h):
    th = read_time_history(run_dir)
    # discrete ball: radiated power at t = 0 (all nodes at T0) gives the area, the point volumes the volume
    area = th["heat_input_W"][0] / (EPS * SIGMA * (T_AMB ** 4 - T0 ** 4))
    snaps = snapshots(run_dir)
    mp0 = read_material_points(run_dir, 0, fields=["temperature", "mass", "volume"])
    volume = float(np.sum(mp0["volume"]))
    mass = float(np.sum(mp0["mass"]))
    r_h = 3.0 * volume / area
    out = []
    ts = np.linspace(0.0, T_END, 201)
    # mean temperature at every step from the enthalpy (constant c: H - H0 = M c (T_mean - T0))
    t_hist = th["time_s"]
    tmean_hist = T0 + (th["enthalpy_J"] - th["enthalpy_J"][0]) / (mass * C)
    profile = dict(x=t_hist * 1e3, y=tmean_hist, x_ref=ts * 1e3, y_ref=[_exact(t) for t in ts],
                   xlabel="t (ms)", ylabel="mean temperature (K)",
                   title="mass-weighted mean temperature (from the enthalpy, every step)",
                   label="HOTM", label_ref="lumped sphere, exact",
                   y_exact=[_exact(t) for t in t_hist], error_label="HOTM - exact (K)")
    for frac in CHECKS:
        target = frac * T_END
        idx = min(range(len(snaps)), key=lambda i: abs(snaps[i][2] - target))
        t = snaps[idx][2]
        if abs(t - target) > 1e-6 * T_END:
            raise RuntimeError(f"no snapshot at t = {target} s (nearest {t} s)")
        mp = read_material_points(run_dir, idx, fields=["temperature", "mass"])
        tmean = float(np.sum(mp["mass"] * mp["temperature"]) / np.sum(mp["mass"]))
        # the enthalpy-based mean must agree with the point average (same lumped enthalpy, e = c T)
        k = int(np.argmin(np.abs(t_hist - t)))
        if abs(tmean_hist[k] - tmean) > 1e-6 * (T0 - tmean) + 1e-9:
            raise RuntimeError(f"mean temperature from the enthalpy ({tmean_hist[k]}) and from the material points "
                               f"({tmean}) differ at t = {t}")
        out.append(dict(quantity=f"mean_drop_{t * 1e3:g}ms", value=T0 - tmean, reference=T0 - _exact(t),
                        tolerance=0.01, min_order=1.6, profile=profile))
        if frac == CHECKS[-1]:
            lumped = dict(quantity=f"drop_vs_discrete_lumped_{t * 1e3:g}ms", value=T0 - tmean,
                          reference=T0 - _exact(t, r_h), tolerance=None, min_order=None)
    out.append(dict(quantity="area_to_volume", value=area / volume, reference=3.0 / R, tolerance=None,
                    min_order=None))
    out.append(lumped)
    return out
