"""Case a: a longitudinal elastic wave in a bar (uniaxial strain) arrives at the analytic speed."""

import math

import numpy as np

import hotm_mechanics as hm

NAME = "a_bar_wave"
L = 1.0e-3          # m, bar length
V0 = 0.01           # m/s, initial velocity (strain V0/c = 7e-5)
T_END = 1.5         # in L/c

DESCRIPTION = f"""\
A bar [0, 2h]^2 x [0, {L * 1e3:g}] mm (Thermo Elastic, rho = {hm.RHO:g} kg/m^3, K = {hm.K_BULK:g} Pa, nu =
{hm.POISSON:g}) with rollers on its four sides (uniaxial strain), its base z = 0 fixed, its top free, and an
initial velocity {V0:g} m/s along z everywhere else; no artificial viscosity. The fixed base sends a
release wave up the bar at c = sqrt((K + 4/3 mu)/rho) = {hm.C_LONG:.4f} m/s; behind it the bar is at rest, so the
total momentum falls linearly, P(t) = P(0) (1 - c t / L), and crosses zero when the wave reaches the free end,
t1 = L / c (all odd modes cross zero there together).

- `wave_speed`: L / t1 with t1 the first zero crossing of momentum_z in time_history.csv (linear interpolation
  between steps), against c."""

PARAMETERS = {"material": f"rho {hm.RHO:g} kg/m^3, K {hm.K_BULK:g} Pa, nu {hm.POISSON:g}, c {hm.C_LONG:.4f} m/s",
              "time": f"{T_END:g} L/c at the stable step (CFL 0.3)", "h": "L/11.3, L/16, L/22.6 (long: L/32)"}

JUSTIFICATION = """\
Tolerance 1% at the finest resolution: the issue's requirement. Expected order 1, not 2: P(0) misses the momentum
of the fixed base nodes (their mass is a layer of order h, so P(0)/(M V0) = 1 - O(h/L)), and the base force
reaches the impedance value rho c V0 A only after a transient of a few h/c; both shift t1 by O(h/c), i.e. a
relative error O(h/L). The dispersion of the discretisation (O(h^2)) is of higher order. Asserted minimum
least-squares order 0.8: the expected 1 less 0.2 for a three-point fit whose pairwise orders scatter because the two
O(h) terms have opposite signs. Rank agreement: the crossing is a smooth function of the run's state; the run is
linear and stable, so summation-order round-off (1e-16 relative per step) stays of that size and the driver's
1e-10 holds."""


def resolutions(level):
    hs = [L / (8 * math.sqrt(2.0)), L / 16.0, L / (16 * math.sqrt(2.0))]
    return hs + ([L / 32.0] if level == "long" else [])


def write_input(h, run_dir, path):
    w = 2.0 * h
    lo, up = [0.0, 0.0, 0.0], [w, w, L]
    bcs = hm.roller_sides(lo, up, h) + [hm.face_bc("Base", lo, up, h, "-z", "xyz")]
    hm.box_input(path, run_dir, lower=lo, upper=up, h=h, rho=hm.RHO, model=hm.elastic_model(), bcs=bcs,
                 initial_velocity=[0.0, 0.0, V0], final_time=T_END * L / hm.C_LONG, comment="case a_bar_wave")


def evaluate(run_dir, h):
    hm.check_ranks(run_dir)
    th = hm.history(run_dir)
    t, P = th["time_s"], th["momentum_z_kg_m_per_s"]
    zc = hm.zero_crossings(t, P)
    if len(zc) == 0:
        raise RuntimeError("momentum_z never crossed zero")
    c = L / zc[0]
    tt = np.linspace(0.0, t[-1], 200)
    profile = dict(x=t * hm.C_LONG / L, y=P / P[0], x_ref=tt * hm.C_LONG / L,
                   y_ref=np.where(tt < 2 * L / hm.C_LONG, 1.0 - tt * hm.C_LONG / L, -1.0),
                   xlabel="t c / L", ylabel="P(t) / P(0)", title="total momentum along the bar",
                   label="HOTM", label_ref="exact (continuum, P(0) = M V0)")
    return [dict(quantity="wave_speed", value=c, reference=hm.C_LONG, tolerance=0.01, min_order=0.8,
                 profile=profile)]
