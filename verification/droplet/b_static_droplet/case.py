"""Case b: a static spherical droplet: the pressure jump equals 2 sigma / R; the spurious velocities are reported."""

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import droplet_common as dc  # noqa: E402
import hotm_results as hr  # noqa: E402

NAME = "b_static_droplet"
R = 1.0e-4
K_BULK, MU = 1.0e7, 0.1
T_END, T_AVG = 6.0e-5, 3.0e-5
D_OVER_H = 2.0
DP = 2.0 * dc.SIGMA / R

DESCRIPTION = f"""\
A liquid ball of radius R = {R * 1e6:g} um (Ti-6Al-4V-like: rho {dc.RHO:g} kg/m^3, sigma {dc.SIGMA:g} N/m), at rest and
at zero pressure at t = 0, under the Surface Tension traction (Spherical Quadric, d = {D_OVER_H:g} h), weakly
compressible (bulk modulus {K_BULK:g} Pa), viscosity {MU:g} Pa s, the paper's artificial viscosity on. The surface
force compresses it and it rings (a breathing mode, period about 2R/c, c = sqrt(K/rho) = {math.sqrt(K_BULK / dc.RHO):.1f}
m/s) while the artificial viscosity damps that; run to {T_END * 1e6:g} us.

- `pressure_jump`: value = the time average over t >= {T_AVG * 1e6:g} us (snapshots every 1 us) of the
  volume-weighted mean pressure -tr(sigma)/3 of the material points; reference 2 sigma / R = {DP:.1f} Pa.
- `spurious_velocity`: value = the largest nodal speed at the end (m/s); reported as the capillary number
  rel_error = mu |v|max / sigma (no tolerance: a report, as the issue asks)."""

PARAMETERS = {"R": f"{R:g} m", "sigma": f"{dc.SIGMA:g} N/m", "K": f"{K_BULK:g} Pa", "mu": f"{MU:g} Pa s",
              "h": "33.3, 25 um (long: 16.7 um)", "d": f"{D_OVER_H:g} h"}

JUSTIFICATION = """\
Tolerance 2% on the pressure jump (the issue's), at the finest resolution, from the error budget of the
equilibrium: (1) the curvature: the spherical quadric fit is exact for nodes on a sphere (unit test, 1e-14); the
nodes leave the sphere only by the compression, uniform to the order of the flow's nonuniformity; (2) the
force balance: with the corrected gradients the internal force of a uniform pressure p on node a is p b_a (the
discrete divergence theorem, to Correction Tolerance 1e-4), and the traction is 2 sigma / R b_a, so p = 2 sigma/R
at rest exactly; (3) the compression shrinks R by p / (3K) = 1.0e-3 (+0.1% in 2 sigma/R); (4) the remaining
oscillation: averaged over >= 2 of its periods its mean is off by at most its amplitude over the number of periods
averaged (amplitude < 20% of 2 sigma/R after 30 us, > 5 periods: < 4%, in practice much less as it decays).
(1)-(3) are below 0.2%; the tolerance leaves the rest to (4). No order: the equilibrium is exact at every h."""


def resolutions(level):
    hs = [1.0e-4 / 3.0, 2.5e-5]
    return hs + ([1.0e-4 / 6.0] if level == "long" else [])


def write_input(h, run_dir, path):
    geos = [("Drop", {"Type": "Sphere", "Radius": R, "Element Size": h})]
    dc.drop_input(path, run_dir, geometries=geos, bulk_modulus=K_BULK, viscosity=MU, neighbourhood=D_OVER_H * h,
                  final_time=T_END, fields_time_interval=1.0e-6, comment="case b_static_droplet")


def evaluate(run_dir, h):
    __import__("hotm_mechanics").check_ranks(run_dir)
    ts, ps = [], []
    for i in range(len(hr.snapshots(run_dir))):
        pm, t = dc.mean_pressure(run_dir, i)
        ts.append(t)
        ps.append(pm)
    ts, ps = np.array(ts), np.array(ps)
    sel = ts >= T_AVG - 1e-12
    if sel.sum() < 10:
        raise RuntimeError(f"only {int(sel.sum())} snapshots after {T_AVG:g} s")
    pbar = float(np.mean(ps[sel]))
    vmax, _ = dc.max_node_speed(run_dir, -1)
    profile = dict(x=ts * 1e6, y=ps, x_ref=ts * 1e6, y_ref=np.full_like(ts, DP), xlabel="t (us)",
                   ylabel="mean pressure (Pa)", title="static droplet: mean pressure", label="HOTM",
                   label_ref="2 sigma / R")
    return [dict(quantity="pressure_jump", value=pbar, reference=DP, tolerance=0.02, profile=profile),
            dict(quantity="spurious_velocity", value=vmax, reference=dc.SIGMA / MU, rel_error=MU * vmax / dc.SIGMA,
                 signed_error=MU * vmax / dc.SIGMA)]
