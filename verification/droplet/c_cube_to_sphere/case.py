"""Case c: the paper's droplet (sec. 4.1): a 1 mm filleted cube of molten Ti-6Al-4V relaxes to a sphere."""

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import droplet_common as dc  # noqa: E402
import hotm_results as hr  # noqa: E402

NAME = "c_cube_to_sphere"
EDGE = 1.0e-3
K_BULK = 3.0e6
R_EQ = 0.617e-3  # the paper's equal-volume radius (0.984 mm^3)
OMEGA2 = math.sqrt(8.0 * dc.SIGMA / (dc.RHO * R_EQ ** 3))  # Rayleigh l = 2 (rad/s)
MU = R_EQ ** 2 * dc.RHO * OMEGA2 / 5.0  # critical damping of l = 2: tau_2 = rho R^2 / (5 mu) = 1 / omega_2
T_END = 3.0e-3
D_OVER_H = 2.0

DESCRIPTION = f"""\
The paper's sec. 4.1: a cube of edge {EDGE * 1e3:g} mm with rounded edges (mesh/Hotm_FilletedCubeGeometry, the
default fillet: volume 0.984 mm^3) of liquid Ti-6Al-4V (rho {dc.RHO:g} kg/m^3, sigma {dc.SIGMA:g} N/m) relaxes under
the Surface Tension traction (Spherical Quadric, d = {D_OVER_H:g} h) to a sphere of the same volume. As the issue
allows, the viscosity is raised to {MU:.3f} Pa s, which damps the l = 2 mode critically (tau_2 = rho R^2 / (5 mu) =
1 / omega_2, omega_2 = {OMEGA2:.0f} rad/s by Rayleigh), and the bulk modulus reduced to {K_BULK:g} Pa (sound speed
{math.sqrt(K_BULK / dc.RHO):.1f} m/s; the Laplace pressure 2 sigma / R = {2 * dc.SIGMA / R_EQ:.0f} Pa compresses the
liquid by {2 * dc.SIGMA / R_EQ / K_BULK:.2%}); run to {T_END * 1e3:g} ms ({T_END * OMEGA2:.1f} / omega_2: the critically damped l = 2
amplitude is then (1 + 10.3) e^-10.3 = 4e-4 of its start).

- `radius_l2_error`: eqs. 64-65 at the end: R^h = the distance of each surface node from the volume-weighted
  centre of the material points, R = the radius of the sphere of the initial (discrete) volume; the integrals by
  the surface nodes with equal weights (the mesh is uniform); value = ||R^h - R|| / ||R||, reported as rel_error.
- `volume`: the material points' total volume at the end against the start.
- `mach_number`: the largest nodal speed over the run's snapshots over the sound speed (a report)."""

PARAMETERS = {"edge": f"{EDGE:g} m", "sigma": f"{dc.SIGMA:g} N/m", "mu": f"{MU:.3f} Pa s", "K": f"{K_BULK:g} Pa",
              "h": "200 um (long: 125, 52, 37 um; 52 um: 7,443 nodes, the paper's middle mesh of 7,409 nodes)", "d": f"{D_OVER_H:g} h",
              "t_end": f"{T_END:g} s"}

JUSTIFICATION = """\
Volume: tolerance 0.5% (the issue's) at every resolution: the point volumes change only by the compression,
p / K = 2 sigma / (R K) = 0.17% at rest plus the dynamic pressure (rho v^2 / K < 0.1% at the measured speeds);
the OTM update V <- det(dF) V has no other volume error. Radius: the equilibrium of the discrete drop is the
shape on which the fitted K is uniform; the fit's error on a non-spherical smooth surface (the unit test's
ellipsoid, an independent measurement: 1.8% at h/R = 0.15, 0.50% at 0.075, order 1.86) bounds how far the
surface nodes may sit from the sphere, plus the residual 4e-4 of the l = 2 amplitude. At the middle mesh (h/R =
0.084, 52 um) that is about 1% curvature error: the tolerance there is the issue's 1.0%. The finest (37 um, h/R = 0.06) asserts the issue's 0.6% (the paper's 0.68% at half its middle mesh size, bettered).
The coarse meshes (125 um; the CI level's 200 um, five elements per edge) assert the volume only and report the
radius error."""


# The long level's three meshes: 125 um (790 nodes), 52 um (7,443 nodes, 37,480 points: the paper's middle mesh of
# 7,409 nodes / 38,048 points) and 37 um (about 2.8 times the nodes). The radius targets per mesh:
RADIUS_TOLERANCE = {5.2e-5: 0.010, 3.7e-5: 0.006}


def resolutions(level):
    return [1.25e-4, 5.2e-5, 3.7e-5] if level == "long" else [2.0e-4]


def write_input(h, run_dir, path):
    geos = [("Cube", {"Type": "Filleted Cube", "Edge Length": EDGE, "Element Size": h})]
    dc.drop_input(path, run_dir, geometries=geos, bulk_modulus=K_BULK, viscosity=MU, neighbourhood=D_OVER_H * h,
                  final_time=T_END, fields_time_interval=T_END / 15.0, history_interval=50,
                  comment="case c_cube_to_sphere")


def radius_error(run_dir, snapshot, R):
    x, _, _, _, _ = dc.surface_nodes(run_dir, snapshot)
    mp = hr.read_material_points(run_dir, snapshot, fields=["volume"])
    c = np.average(np.asarray(mp["position"], float), axis=0, weights=np.asarray(mp["volume"], float).reshape(-1))
    r = np.linalg.norm(x - c, axis=1)
    return float(math.sqrt(np.mean((r - R) ** 2) / np.mean(np.full_like(r, R) ** 2))), mp["time"]


def evaluate(run_dir, h):
    __import__("hotm_mechanics").check_ranks(run_dir)
    th = hr.read_time_history(run_dir)
    V0, V1 = float(th["volume_m3"][0]), float(th["volume_m3"][-1])
    R = dc.equal_volume_radius(V0)
    n = len(hr.snapshots(run_dir))
    ts, es, vmax = [], [], 0.0
    for i in range(n):
        e, t = radius_error(run_dir, i, R)
        ts.append(t)
        es.append(e)
        vmax = max(vmax, dc.max_node_speed(run_dir, i)[0])
    ts, es = np.array(ts), np.array(es)
    profile = dict(x=ts * 1e3, y=es, x_ref=ts * 1e3, y_ref=np.zeros_like(ts), xlabel="t (ms)",
                   ylabel="||R^h - R|| / ||R||", title="filleted cube relaxing to a sphere", label="HOTM",
                   label_ref="sphere")
    tol = next((t for hh, t in RADIUS_TOLERANCE.items() if abs(h - hh) < 1e-3 * hh), None)
    c = math.sqrt(K_BULK / dc.RHO)
    return [dict(quantity="radius_l2_error", value=es[-1], reference=0.0, rel_error=es[-1], signed_error=es[-1],
                 tolerance=tol, asserted_at="every", profile=profile),
            dict(quantity="volume", value=V1, reference=V0, tolerance=0.005, asserted_at="every"),
            dict(quantity="mach_number", value=vmax / c, reference=0.0, rel_error=vmax / c, signed_error=vmax / c)]
