"""Case e: Marangoni flow of a flat liquid layer under an imposed linear surface temperature gradient."""

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import droplet_common as dc  # noqa: E402
import hotm_results as hr  # noqa: E402
import hotm_mechanics as hm  # noqa: E402

NAME = "e_marangoni_layer"
H = 1.0e-4                  # layer depth (m)
W = 3.0 * H                 # width (y)
LX = 6.0 * H                # length (x)
MU = 0.05                   # Pa s
NU = MU / dc.RHO            # m^2/s
T_VISC = H * H / NU         # viscous time H^2 / nu (s)
DSIGMA_DT = -2.6e-4         # N/(m K), Ti-6Al-4V's
RE = 0.02                   # chosen Reynolds number u_s H / nu of the 2-D Couette flow (small: Stokes flow)
TAU = RE * NU * MU / H ** 2  # the Marangoni shear stress |dsigma/dT dT/dx| that gives it (Pa)
GRAD_T = TAU / abs(DSIGMA_DT)  # imposed dT/dx (K/m), hotter towards +x: the surface is pulled towards -x
T_COLD = 2000.0
T_HOT = T_COLD + GRAD_T * LX
SOUND = 2.0                 # m/s: c = sqrt(K/rho), 100 times the surface speed
K_BULK = dc.RHO * SOUND ** 2
T_END = 2.5 * T_VISC
D_OVER_H = 2.1                # not 2: the box carries nodes at exact multiples of h (below)
CP, KTH = 10.0, 1000.0      # J/(kg K), W/(m K): diffusivity KTH/(rho CP) holds the linear temperature (below)
TAU_SIGNED = DSIGMA_DT * GRAD_T


def u_surface(y):
    """Fully developed surface speed (signed, along x) at the distance y from the mid-plane of the layer."""
    s = 1.0
    for n in range(60):
        k = (2 * n + 1) * math.pi / (2.0 * H)
        s += 2.0 * (-1) ** n * np.cosh(k * y) / ((k * H) ** 2 * math.sinh(k * W / 2.0))
    return TAU_SIGNED * H / MU * s


DESCRIPTION = f"""\
A liquid layer [0, {LX * 1e6:g}] x [0, {W * 1e6:g}] x [0, {H * 1e6:g}] um (depth H = {H * 1e6:g} um; rho {dc.RHO:g} kg/m^3,
mu {MU:g} Pa s) on a no-slip base (z = 0, every velocity component 0), every other face free, under the Marangoni
traction only (dsigma/dT = {DSIGMA_DT:g} N/(m K), Gradient Neighbourhood {D_OVER_H:g} h). The temperature is held
linear, T = {T_COLD:g} K + G x with G = {GRAD_T:.4g} K/m: Prescribed Temperature on the two end faces (x = 0: {T_COLD:g} K,
x = {LX * 1e6:g} um: {T_HOT:.4g} K) and conduction with a diffusivity k/(rho c_p) = {KTH / (dc.RHO * CP):.3g} m^2/s, so that
the conduction time L^2/alpha = {LX ** 2 * dc.RHO * CP / KTH:.2e} s is 1/{T_VISC / (LX ** 2 * dc.RHO * CP / KTH):.0f} of
the viscous time and the Peclet number u_s L / alpha = {abs(TAU_SIGNED) * H / MU * LX * dc.RHO * CP / KTH:.1e}: the
flow cannot advect the profile. (Zero conduction would not do: there is no way to start from a linear field, and
the flow would carry it.) The stress tau = dsigma/dT G = {TAU_SIGNED:.4g} Pa acts on every free face along which T
varies: the top and the two side faces y = 0, W (the end faces are isothermal).

Analytic flow (derived for this set-up): the layer is open (free ends), so there is no return flow and no pressure
gradient; far from the ends the flow is u_x(y, z), harmonic in the cross-section, u = 0 at z = 0, mu du/dn = tau
on the top and on both sides. With u = tau z / mu + v: v = sum_n a_n cosh(k_n y) sin(k_n z), k_n = (2n+1) pi/(2H),
a_n = 2 tau / (mu H k_n^2 sinh(k_n W/2)), so at the top u_s(y) = (tau H / mu) [1 + sum_n 2 (-1)^n cosh(k_n y) /
((k_n H)^2 sinh(k_n W/2))] (y from the mid-plane): {u_surface(0.0) / (TAU_SIGNED * H / MU):.4f} tau H / mu at the
centre (1: the 2-D Couette value tau H / mu of an infinitely wide layer; a closed cavity would have return flow and
tau H / (4 mu)). Reynolds number {RE:g}: Stokes flow; shear strain at the end u_s t / H = {abs(u_surface(0.0)) * T_END / H:.3f}.

- `surface_velocity`: the mean u_x of the top surface nodes (normal within 25 deg of +z) with |x - L/2| <= H/2 and
  |y - W/2| <= W/6 at the end ({T_END / T_VISC:g} H^2 / nu = {T_END * 1e3:.3g} ms), against the mean of u_s(y) at those nodes.
- `steadiness`: that mean at 90% of the run (value) against the end (reference): its change over the last 10% (a report).
- `temperature_gradient`: the least-squares dT/dx of those top nodes' temperatures (|x - L/2| <= H) against G (a report).
- `mach_number`: the largest nodal speed over c = sqrt(K/rho) = {SOUND:g} m/s (a report)."""

PARAMETERS = {"H, W, L": f"{H:g}, {W:g}, {LX:g} m", "mu": f"{MU:g} Pa s", "dsigma/dT": f"{DSIGMA_DT:g} N/(m K)",
              "G": f"{GRAD_T:.4g} K/m", "tau": f"{TAU_SIGNED:.4g} Pa", "K": f"{K_BULK:.4g} Pa (c = {SOUND:g} m/s)",
              "c_p, k": f"{CP:g} J/(kg K), {KTH:g} W/(m K)", "artificial viscosity": "off",
              "h": "H/2 (long: H/2, H/3, H/4)", "t_end": f"{T_END:.4g} s = {T_END / T_VISC:g} H^2/nu"}

JUSTIFICATION = f"""\
Tolerance 5% (the issue's) on the surface velocity at the finest resolution, from the size of the departures from
the analytic fully developed Stokes flow: (1) the start-up transient: its slowest mode decays like
exp(-(pi/2H)^2 nu t) with a weight below 8/pi^2 of the steady value (first Stokes problem), so after {T_END / T_VISC:g} H^2/nu
it is {8 / math.pi ** 2 * math.exp(-(math.pi / 2) ** 2 * T_END / T_VISC):.2%}; (2) the ends: the perturbation of a
free end decays over about H/2 in a layer with a free top and a no-slip base (Stokes eigenfunctions), and the
measured nodes are at least 2.5 H from either end: < 0.5%; (3) inertia: Re = {RE:g}; the compressibility: Mach
~1e-2, dynamic pressure ~ rho u^2 / K < 1e-4; (4) the geometry: the shear strain at the end ({abs(u_surface(0.0)) * T_END / H:.1%})
tilts the end faces; the top stays flat (unidirectional flow has no normal stress). (1)-(4) total below 1%; the
rest is the discretisation (the least-squares surface gradient is exact for a linear T; the traction is
integrated with each node's tributary area; the 2-D part of the flow, linear in z, is reproduced exactly by the
linearly consistent LME approximation; the side-wall part is smooth). The temperature gradient is a report: the
end faces' Prescribed Temperature and conduction give T linear to the solver tolerance. The Gradient
Neighbourhood is 2.1 h, not 2 h: the box's edges carry nodes at exact multiples of h, so with d = 2 h a node at
the distance d was in or out of the fit by round-off, which differs between rank counts (the rank agreement
failed by 6e-7 with d = 2 h; with 2.1 h it holds to 1e-10)."""


def resolutions(level):
    return [H / 2.0, H / 3.0, H / 4.0] if level == "long" else [H / 2.0]


def write_input(h, run_dir, path):
    eps = 0.2 * h
    big = 1.0
    ends = [("Cold End", {"Type": "Prescribed Temperature", "Temperature": T_COLD,
                          "Box Lower": [-big, -big, -big], "Box Upper": [eps, big, big]}),
            ("Hot End", {"Type": "Prescribed Temperature", "Temperature": T_HOT,
                         "Box Lower": [LX - eps, -big, -big], "Box Upper": [big, big, big]})]
    dc.liquid_input(
        path, run_dir, comment="case e_marangoni_layer",
        geometries=[("Layer", {"Type": "Box", "Lower Corner": [0.0, 0.0, 0.0], "Upper Corner": [LX, W, H],
                               "Element Size": h})],
        material={"Type": "Constant Properties", "Density": dc.RHO, "Specific Heat": CP,
                  "Thermal Conductivity": KTH, "Melting Temperature": 1900.0},
        stress_model={"Type": "Newtonian Liquid", "Bulk Modulus": K_BULK, "Viscosity": MU},
        regions={"Layer": {"Initial Temperature": T_COLD}},
        mechanics={"Artificial Viscosity": False},
        velocity_bcs=[("Base", {"Components": "xyz", "Velocity": [0.0, 0.0, 0.0], "Box Lower": [-big, -big, -big],
                                "Box Upper": [big, big, 0.01 * h]})],
        tractions=[("Marangoni", {"Type": "Marangoni", "Surface Tension": dc.SIGMA,
                                  "Surface Tension Temperature Coefficient": DSIGMA_DT,
                                  "Reference Temperature": T_COLD, "Gradient Neighbourhood": D_OVER_H * h})],
        heat_fluxes=ends, thermal_solver={"Newton Tolerance": 1e-11, "Integration Correction Tolerance": 1e-12, "Linear Solver": {"Solver Parameters": {
            "Convergence Tolerance": 1e-13, "Maximum Iterations": 5000}}},
        final_time=T_END, time_step=T_END / 50.0, fields_time_interval=T_END / 20.0, history_interval=20)


def _top_centre(run_dir, snapshot, half_x):
    n = hr.read_nodes(run_dir, snapshot, fields=["surface_area_vector", "velocity", "temperature"])
    b = np.asarray(n["surface_area_vector"], float).reshape(-1, 3)
    a = np.linalg.norm(b, axis=1)
    x = np.asarray(n["position"], float)
    top = (a > 0) & (b[:, 2] > math.cos(math.radians(25.0)) * np.where(a > 0, a, 1.0))
    sel = top & (np.abs(x[:, 0] - LX / 2) <= half_x) & (np.abs(x[:, 1] - W / 2) <= W / 6)
    if sel.sum() < 3:
        raise RuntimeError(f"only {int(sel.sum())} top surface nodes near the centre")
    v = np.asarray(n["velocity"], float).reshape(-1, 3)[sel]
    T = np.asarray(n["temperature"], float).reshape(-1)[sel]
    return x[sel], v, T, n["time"]


def evaluate(run_dir, h):
    hm.check_ranks(run_dir)
    ns = len(hr.snapshots(run_dir))
    ts, us, vmax = [], [], 0.0
    for i in range(ns):
        x, v, _, t = _top_centre(run_dir, i, H / 2)
        ts.append(t)
        us.append(float(np.mean(v[:, 0])))
        vmax = max(vmax, dc.max_node_speed(run_dir, i)[0])
    ts, us = np.array(ts), np.array(us)
    x, v, _, t = _top_centre(run_dir, -1, H / 2)
    ref = float(np.mean(u_surface(x[:, 1] - W / 2)))
    i0 = int(np.argmin(np.abs(ts - 0.9 * ts[-1])))
    xg, _, Tg, _ = _top_centre(run_dir, -1, H)
    grad = float(np.polyfit(xg[:, 0], Tg, 1)[0])
    tf = np.linspace(0.0, ts[-1], 200)
    profile = dict(x=ts * 1e3, y=us, x_ref=tf * 1e3, y_ref=np.full_like(tf, ref), xlabel="t (ms)",
                   ylabel="mean surface u_x at the centre (m/s)", label="HOTM (top surface nodes)",
                   label_ref="steady analytic u_s", title="Marangoni layer: surface velocity")
    c = math.sqrt(K_BULK / dc.RHO)
    drift = (us[-1] - us[i0]) / abs(us[-1])
    return [dict(quantity="surface_velocity", value=us[-1], reference=ref, tolerance=0.05, profile=profile),
            dict(quantity="steadiness", value=us[i0], reference=us[-1], rel_error=abs(drift), signed_error=drift),
            dict(quantity="temperature_gradient", value=grad, reference=GRAD_T),
            dict(quantity="mach_number", value=vmax / c, reference=0.0, rel_error=vmax / c, signed_error=vmax / c)]
