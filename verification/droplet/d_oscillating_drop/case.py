"""Case d: an l = 2 oscillating droplet: Rayleigh's frequency and Lamb's damping."""

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import droplet_common as dc  # noqa: E402
import hotm_results as hr  # noqa: E402
import hotm_mechanics as hm  # noqa: E402

NAME = "d_oscillating_drop"
R = 1.0e-4                      # m
L_MODE = 2
OMEGA = math.sqrt(L_MODE * (L_MODE - 1) * (L_MODE + 2) * dc.SIGMA / (dc.RHO * R ** 3))  # Rayleigh (rad/s)
GAMMA_OVER_OMEGA = 0.05         # chosen: Lamb's decay rate over the frequency
GAMMA = GAMMA_OVER_OMEGA * OMEGA  # Lamb: (l - 1)(2l + 1) nu / R^2 (1/s)
MU = GAMMA * dc.RHO * R ** 2 / ((L_MODE - 1) * (2 * L_MODE + 1))  # Pa s
EPS = 0.05                      # initial amplitude of r = R (1 + eps P_2 sin(omega t))
A = EPS * OMEGA                 # the affine field v = A (-x/2, -y/2, z): the l = 2 potential flow, amplitude eps
SOUND = 4.0 * OMEGA * R         # c = 4 omega R: compressibility shifts omega by O((omega R / c)^2) ~ 0.3%
K_BULK = dc.RHO * SOUND ** 2
# The ball starts at its Laplace pressure: a stress-free volume larger by Theta = 1 + 4 sigma / (R K) (the Newtonian
# Liquid's p = K/2 (J - Theta/J), Theta = (1 + alpha (T - T_ref))^6, T - T_ref = 1 K, no thermal solve) gives the
# mean stress -2 sigma / R at J = 1, so that no breathing mode starts (nothing would damp it: no bulk viscosity).
T_DROP, T_REF = 2000.0, 1999.0
THETA = 1.0 + 4.0 * dc.SIGMA / (R * K_BULK)
ALPHA = THETA ** (1.0 / 6.0) - 1.0
PERIOD = 2 * math.pi / OMEGA
T_END = 3.0 * PERIOD
D_OVER_H = 1.5                  # the curvature fit neighbourhood d / h (below)

DESCRIPTION = f"""\
A liquid ball of radius R = {R * 1e6:g} um (rho {dc.RHO:g} kg/m^3, sigma {dc.SIGMA:g} N/m, mu {MU:.4g} Pa s) under the
Surface Tension traction (Spherical Quadric, d = {D_OVER_H:g} h), started as a sphere with the affine velocity
v = A (-x/2, -y/2, z) (`Initial Velocity Gradient` diag(-A/2, -A/2, A), A = eps omega, eps = {EPS:g}): the gradient of
the potential r^2 P_2(cos theta), i.e. exactly the l = 2 mode's velocity at the moment its displacement is zero; the
shape then follows r = R (1 + eps e^(-gamma t) P_2 sin(omega t)). Run for 3 periods ({T_END * 1e6:.1f} us).

- Shape signal: Q(t) = sum_p V_p (z^2 - (x^2 + y^2)/2) / sum_p V_p r^2 of the material points about their centroid
  (= eps e^(-gamma t) sin(omega t) + O(eps^2)), minus Q(0); snapshots every period / 24.
- `frequency`: pi over the mean spacing of the zero crossings of Q (least-squares slope of the crossing times
  against their index), against Rayleigh's omega^2 = l (l-1)(l+2) sigma / (rho R^3) = {OMEGA:.1f} rad/s (period
  {PERIOD * 1e6:.2f} us).
- `damping`: the decay rate of the envelope: least-squares slope of log |Q| at its extrema (parabola through the
  samples) against time, against Lamb's (l-1)(2l+1) nu / R^2 = {GAMMA:.1f} 1/s (nu = mu / rho).
- `mach_number`: the largest nodal speed over the snapshots over c = sqrt(K/rho) = {SOUND:.2f} m/s (a report).
- `amplitude`: the first extremum of Q against eps (a report: checks that the initial field is the mode)."""

PARAMETERS = {"R": f"{R:g} m", "sigma": f"{dc.SIGMA:g} N/m", "rho": f"{dc.RHO:g} kg/m^3", "mu": f"{MU:.4g} Pa s",
              "K": f"{K_BULK:.4g} Pa (c = {SOUND:.2f} m/s = 4 omega R)", "eps": f"{EPS:g}",
              "A": f"{A:.1f} 1/s", "artificial viscosity": "off", "Surface Geometry": "Triangles",
              "h": "R/4 (long: R/4, R/5, R/6)",
              "d": f"{D_OVER_H:g} h", "t_end": f"{T_END:.4g} s (3 periods)"}

JUSTIFICATION = f"""\
Frequency, 5% (the issue's) at the finest resolution. Independent bounds of the model's departures from Rayleigh's
inviscid, incompressible, small-amplitude drop: viscosity shifts the observed frequency to sqrt(omega^2 - gamma^2),
-{(1 - math.sqrt(1 - GAMMA_OVER_OMEGA ** 2)):.2%}; the compressibility (c = 4 omega R) shifts it by O((omega R/c)^2) =
{(1 / 16):.1%} times a coefficient below 1 (the interior potential j_2(kr) instead of r^2); the amplitude eps = {EPS:g}
shifts it by O(eps^2) (Tsamopoulos & Brown 1983: about -0.2% here); the mass density times R^3 is fixed by the
mass, so the Laplace compression of the ball (p/K = {2 * dc.SIGMA / R / K_BULK:.1%}) does not enter omega. The rest of
the 5% is the discretisation: the curvature fit's error on the perturbed sphere (the spherical quadric is exact on
the sphere; on the unit test's ellipsoid its error is 1.8% of K at h/R = 0.15) and the surface's node-scale roughness.
Damping, 20% (the issue's): Lamb's rate is the irrotational (low-viscosity) limit; the vortical boundary layer
corrects it by O((nu / (omega R^2))^(1/2)) = {math.sqrt(GAMMA_OVER_OMEGA / 5):.0%} times a coefficient of order one
(gamma / omega = {GAMMA_OVER_OMEGA:g} was chosen so that three periods lose 1 - e^(-3 2 pi {GAMMA_OVER_OMEGA:g}) = {1 - math.exp(-6 * math.pi * GAMMA_OVER_OMEGA):.0%}
of the amplitude, a rate measurable against the scheme's own dissipation). Artificial viscosity is off: the
Lew-Ortiz term acts in compression and would add a damping Lamb's formula does not have; the only dissipation is
the physical viscosity (Newtonian Liquid: deviatoric only) and the scheme's; the ball starts at its Laplace
pressure (a stress-free volume larger by 4 sigma / (R K), set through the liquid's thermal expansion at a fixed
temperature), so no breathing mode starts either. Mechanics/Surface Geometry is `Triangles`: with `Nanson` the
incremental area vectors drift from the surface and the surface tension does net positive work on the drop
(measured at h = R/4: traction work 4.6e-9 J over three periods for a kinetic energy of 2.0e-9 J at the start),
which cancels most of the viscous damping (-60% against Lamb) and grows node-scale velocities after two periods.
The neighbourhood d = 1.5 h (not the 2 h of cases a-c): the fit of the l = 2 perturbation's curvature is smoothed
over the cap of radius d, an error that grows like (d/R)^2 (measured at R/4: frequency -6.7% with d = 2 h, -4.6%
with 1.5 h; at R/5 with 2 h: -4.6%); 1.5 h still gives every node the 5 neighbours the quadric needs (hotm checks
it before the first step). No order is asserted (the curvature fit's
order on curved surfaces is ~2, but the measured errors include the amplitude and viscous shifts, which do not fall
with h)."""


def resolutions(level):
    return [R / 4.0, R / 5.0, R / 6.0] if level == "long" else [R / 4.0]


def write_input(h, run_dir, path):
    dc.liquid_input(
        path, run_dir, comment="case d_oscillating_drop",
        geometries=[("Drop", {"Type": "Sphere", "Radius": R, "Element Size": h})],
        material={"Type": "Constant Properties", "Density": dc.RHO, "Specific Heat": 700.0,
                  "Thermal Conductivity": 30.0, "Melting Temperature": 1900.0},
        stress_model={"Type": "Newtonian Liquid", "Bulk Modulus": K_BULK, "Viscosity": MU,
                      "Thermal Expansion Coefficient": ALPHA, "Reference Temperature": T_REF},
        regions={"Drop": {"Initial Temperature": T_DROP,
                          "Initial Velocity Gradient": [-A / 2, 0, 0, 0, -A / 2, 0, 0, 0, A]}},
        mechanics={"Artificial Viscosity": False, "Surface Geometry": "Triangles"},
        tractions=[("Surface Tension", {"Type": "Surface Tension", "Surface Tension": dc.SIGMA,
                                        "Curvature Neighbourhood": D_OVER_H * h})],
        final_time=T_END, fields_time_interval=PERIOD / 24.0, history_interval=20)


def evaluate(run_dir, h):
    hm.check_ranks(run_dir)
    n = len(hr.snapshots(run_dir))
    ts, qs, vmax = [], [], 0.0
    for i in range(n):
        q, t = dc.quadrupole_moment(run_dir, i)
        ts.append(t)
        qs.append(q)
        vmax = max(vmax, dc.max_node_speed(run_dir, i)[0])
    ts, qs = np.array(ts), np.array(qs) - qs[0]
    zc = hm.zero_crossings(ts[1:], qs[1:])
    if len(zc) < 3:
        raise RuntimeError(f"only {len(zc)} zero crossings of Q in {ts[-1]:g} s")
    half = float(np.polyfit(np.arange(len(zc)), zc, 1)[0])
    omega = math.pi / half
    te, qe = dc.extrema(ts, qs)
    if len(te) < 3:
        raise RuntimeError(f"only {len(te)} extrema of Q")
    gamma = -float(np.polyfit(te, np.log(np.abs(qe)), 1)[0])
    model = EPS * np.exp(-GAMMA * ts) * np.sin(OMEGA * ts)
    tf = np.linspace(0, ts[-1], 400)
    profile = dict(x=ts * 1e6, y=qs, x_ref=tf * 1e6, y_ref=EPS * np.exp(-GAMMA * tf) * np.sin(OMEGA * tf),
                   y_exact=model, xlabel="t (us)", ylabel="Q(t) - Q(0)", label="HOTM (material points)",
                   label_ref="eps e^(-gamma t) sin(omega t), Rayleigh + Lamb",
                   title="l = 2 oscillating drop: shape moment")
    c = math.sqrt(K_BULK / dc.RHO)
    return [dict(quantity="frequency", value=omega, reference=OMEGA, tolerance=0.05, profile=profile),
            dict(quantity="damping", value=gamma, reference=GAMMA, tolerance=0.20, profile=profile),
            dict(quantity="amplitude", value=float(abs(qe[0])), reference=EPS),
            dict(quantity="mach_number", value=vmax / c, reference=0.0, rel_error=vmax / c, signed_error=vmax / c)]
