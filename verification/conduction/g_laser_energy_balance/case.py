"""Case g: energy balance of a moving-laser run with convection, radiation and melting."""

import math
import os

import numpy as np

from hotm_inputs import render_template, refinement_series
from hotm_results import read_time_history

NAME = "g_laser_energy_balance"

BOX = (0.0, 300.0e-6, 0.0, 120.0e-6, -80.0e-6, 0.0)   # m: x0, x1, y0 (symmetry plane), y1, z0, z1
P, ABSORPTIVITY, W = 60.0, 0.5, 60.0e-6                  # W, -, m (1/e^2 radius)
X_START, X_END, V = 80.0e-6, 220.0e-6, 0.5              # m, m, m/s: on for (X_END - X_START) / V = 0.28 ms
T_END = 0.35e-3
T0, HTC, EMISSIVITY = 300.0, 1.0e4, 0.8
H_COARSE = 28.0e-6
STEPS_COARSE = 25                                       # backward-Euler steps at H_COARSE, proportional to 1/h
T_ON = (X_END - X_START) / V
# Graded Box: the element size is h on the top face (within FINE_DISTANCE of it), grows by GROWTH per element
# with depth and is capped at H_MAX_OVER_H * h. Uniform on the top face, so the beam's surface quadrature is that
# of a uniform mesh (see JUSTIFICATION).
FINE_DISTANCE, GROWTH, H_MAX_OVER_H = 0.0, 1.3, 3.0


def _absorbed():
    """A P times the time integral of the beam's share on the top face [x0, x1] x [0, y1]: the Gaussian is
    separable, so the share is 1/2 [erf(sqrt2 (x1 - xc) / w) - erf(sqrt2 (x0 - xc) / w)] * 1/2 erf(sqrt2 y1 / w);
    xc(t) = X_START + V t. (The truncation at 3 w drops e^-18 of the beam: left out.)"""
    s2 = math.sqrt(2.0) / W
    n = 4000
    total = 0.0
    for k in range(n + 1):
        xc = X_START + V * T_ON * k / n
        share = 0.5 * (math.erf(s2 * (BOX[1] - xc)) - math.erf(s2 * (BOX[0] - xc))) * 0.5 * math.erf(s2 * BOX[3])
        total += share * (1.0 if 0 < k < n else 0.5)  # trapezoid rule, error ~1e-9 here
    return ABSORPTIVITY * P * T_ON * total / n


ABSORBED = _absorbed()

DESCRIPTION = f"""\
A Gaussian beam (P = {P:g} W, A = {ABSORPTIVITY:g}, w = {W * 1e6:g} um) moves at {V:g} m/s from x = {X_START * 1e6:g} to
{X_END * 1e6:g} um along the symmetry plane y = 0 of a half plate [{BOX[0] * 1e6:g}, {BOX[1] * 1e6:g}] x [0, {BOX[3] * 1e6:g}] x
[{BOX[4] * 1e6:g}, 0] um (steel-like, temperature-dependent c and k, latent heat 2.7e5 J/kg at 1700 K, which the beam
reaches), cooled on every face by convection (h = {HTC:g} W/(m^2 K)) and radiation (eps = {EMISSIVITY:g}) to {T0:g} K,
and followed to t = {T_END * 1e3:g} ms. Energy balance: the absorbed energy E_abs = A P times the time integral of the beam's share on the
plate's top face (erf form; about A P t_on / 2 for the half plate, less the beam's tails beyond the plate's edges) must equal the change of the internal energy (the lumped nodal
enthalpy, latent heat included: enthalpy_J in time_history.csv) plus the losses (minus the Convection and
Radiation heat integrals). `energy_balance`: value = dE + losses, reference = E_abs. `discrete_balance`: the
same with the laser's discrete heat integral as the reference, which backward Euler conserves to round-off
and the Newton tolerance (asserted 1e-6)."""

PARAMETERS = {
    "beam": f"P = {P:g} W, A = {ABSORPTIVITY:g}, w = {W * 1e6:g} um, {V:g} m/s, on {T_ON * 1e3:g} ms",
    "losses": f"convection h = {HTC:g} W/(m^2 K), radiation eps = {EMISSIVITY:g}, ambient {T0:g} K, every face",
    "time": f"{T_END * 1e3:g} ms, backward Euler, {STEPS_COARSE} steps at h = {H_COARSE * 1e6:g} um, proportional to 1/h",
    "absorbed energy": f"{ABSORBED:.6e} J",
    "mesh": f"graded Box: h on the top face, growth {GROWTH:g} with depth, at most {H_MAX_OVER_H:g} h",
}

JUSTIFICATION = """\
Tolerance 0.5% (the issue's) on the balance against the exact absorbed energy. Backward Euler conserves the
lumped enthalpy exactly (`discrete_balance`, 2e-13 to 5e-13 measured, 1e-14 before the integration correction;
asserted 1e-6), so what remains is the surface
quadrature of the beam (each node's projected tributary area times the flux at the node) and its time
quadrature (each step deposits the beam's average over the step: the step is cut into pieces along which the
beam moves at most w / 5, and the laser's on-time within each piece is exact). Measured: 0.24%, 0.20%, 0.04% at
h = 28, 20, 14 um (and 0.04%, 0.007%, 0.02% at 20, 14, 10 um in an earlier series): at the level of the
quadrature's scatter on unstructured meshes, so no order is asserted. Before the loads were averaged over the step, the right-end sample dropped the last step of the beam
(errors 3.7%, 0.6%, 1.8% that did not converge).
Those figures are from a uniform mesh. The plate is now a graded Box (2026-12-22): h on the top face, growing by
1.3 per element with depth, capped at 3 h: 510, 918, 1891 tets at h = 28, 20, 14 um against 887, 2507, 5571 for
the uniform mesh. Measured: -0.34%, +0.12%, +0.057% (1 and 2 ranks identical), within the same 0.5%: the top face
keeps the uniform size h, so the beam's quadrature is that of a uniform surface mesh. A first try refined along
the track line instead (h within 30 um of y = z = 0, the same growth and cap: 382, 739, 1396 tets) and failed
at 1.62%, 1.62%, 1.29%: where the surface mesh grades under the beam, a node's tributary area (a third of its
triangles') is no longer centred on it, and the lumped quadrature takes an error proportional to the size
gradient (0.3 here) that does not vanish with h."""


def resolutions(level):
    return refinement_series(H_COARSE, level)


def write_input(h, run_dir, path):
    steps = int(round(STEPS_COARSE * H_COARSE / h))
    render_template(os.path.join(os.path.dirname(__file__), "input.xml.in"), path,
                    LOWER=[BOX[0], BOX[2], BOX[4]], UPPER=[BOX[1], BOX[3], BOX[5]], H=h, H_MAX=H_MAX_OVER_H * h,
                    FINE_DISTANCE=FINE_DISTANCE, GROWTH=GROWTH, T0=T0, POWER=P,
                    ABSORPTIVITY=ABSORPTIVITY, W=W, PATH=[X_START, 0.0, 0.0, X_END, 0.0, 0.0], SPEED=[V], HTC=HTC,
                    EMISSIVITY=EMISSIVITY, FINAL_TIME=T_END, DT=T_END / steps, RUN_DIR=run_dir)


def evaluate(run_dir, h):
    th = read_time_history(run_dir)
    dE = th["enthalpy_J"][-1] - th["enthalpy_J"][0]
    losses = -(th["heat_integral_J:Cooling"][-1] + th["heat_integral_J:Glow"][-1])
    laser = th["heat_integral_J:Laser"][-1]
    t = th["time_s"]
    profile = dict(x=t * 1e3, y=(th["enthalpy_J"] - th["enthalpy_J"][0]) + (-(th["heat_integral_J:Cooling"] +
                   th["heat_integral_J:Glow"])), x_ref=t * 1e3,
                   y_ref=ABSORBED * np.clip(t, 0.0, T_ON) / T_ON,
                   xlabel="time (ms)", ylabel="energy (J)", title="internal energy change + losses",
                   label="HOTM: dE + losses", label_ref="absorbed (linear in t: approximate in time, exact at the end)")
    return [
        dict(quantity="energy_balance", value=float(dE + losses), reference=ABSORBED, tolerance=0.005,
             min_order=None, profile=profile),
        dict(quantity="discrete_balance", value=float(dE + losses), reference=float(laser), tolerance=1e-6,
             min_order=None),
    ]
