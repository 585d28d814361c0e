"""Case a: the curvature of sampled spheres of two radii converges to 1/R (mean curvature) at order >= 1."""

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import droplet_common as dc  # noqa: E402

NAME = "a_curvature"
R1, R2 = 1.0e-4, 1.5e-4
C1, C2 = [0.0, 0.0, 0.0], [1.0e-3, 0.0, 0.0]
D_OVER_H = 2.0

DESCRIPTION = f"""\
Two liquid balls (Gmsh, boundary nodes on the spheres) of radii R1 = {R1 * 1e6:g} um and R2 = {R2 * 1e6:g} um, meshed
with the same element size h, at rest; one step of the explicit mechanics with the Surface Tension traction, whose
curvature at every surface node is written as `surface_curvature` (K = kappa_1 + kappa_2; exact: 2/R). The
method here is the plain 'Quadric Fit' (heights over the tangent plane, normal refitted once) with the neighbourhood
d = {D_OVER_H:g} h: the default 'Spherical Quadric' reproduces a sphere to round-off by construction (unit test
SurfaceCurvature.SpheresAndEllipsoidConverge, which also measures both on an ellipsoid), so it cannot show a rate here. (Corrected Gradients off: with two bodies the symmetric correction's
null-space projection, which is global and not per body, blows the first step up; the curvature written is that
of the initial state anyway.)

- `mean_curvature_R1`, `mean_curvature_R2`: value = the mean over the ball's surface nodes of K R / 2 (exact 1);
  rel_error = the root mean square of K R / 2 - 1 over them (the L2 error of the mean curvature against 1/R)."""

PARAMETERS = {"radii": f"{R1:g}, {R2:g} m", "h": "30, 20, 13.3 um (long: 10 um)", "d": f"{D_OVER_H:g} h",
              "method": "Quadric Fit"}

JUSTIFICATION = """\
Minimum order 1 (the issue's requirement): a least-squares quadric reproduces a smooth surface's second-order
Taylor terms, so the curvature error is that of the truncated cubic and quartic terms over the fit radius d,
O(d) on a general irregular sample and O(d^2) where the sample is symmetric enough for the odd terms to cancel;
with d proportional to h this is order 1 at least. On a sphere the quartic term dominates: w = -r^2/(2R) -
r^4/(8R^3) fitted by a quadric over |r| < d gives a relative curvature error of order (d/R)^2/4, i.e. order 2,
which is what the unit test measures (1.97). Tolerance at the finest resolution: (d/R)^2 / 2, twice that estimate
(0.036 for R1 at h = 13.3 um), so that the check fails if the fit loses its second-order terms."""


def resolutions(level):
    hs = [3.0e-5, 2.0e-5, 1.0e-4 / 7.5]
    return hs + ([1.0e-5] if level == "long" else [])


def write_input(h, run_dir, path):
    geos = [("Small", {"Type": "Sphere", "Center": C1, "Radius": R1, "Element Size": h}),
            ("Large", {"Type": "Sphere", "Center": C2, "Radius": R2, "Element Size": h})]
    dc.drop_input(path, run_dir, geometries=geos, bulk_modulus=1.0e7, viscosity=0.1, neighbourhood=D_OVER_H * h,
                  final_time=1.0, max_steps=1, fields_step_interval=1, method="Quadric Fit",
                  corrected_gradients=False,
                  comment="case a_curvature")


def evaluate(run_dir, h):
    __import__("hotm_mechanics").check_ranks(run_dir)
    x, K, _, body, _ = dc.surface_nodes(run_dir, 0)
    out = []
    for R, c, name in ((R1, C1, "mean_curvature_R1"), (R2, C2, "mean_curvature_R2")):
        sel = np.linalg.norm(x - np.asarray(c), axis=1) < 1.5 * R
        if sel.sum() < 20:
            raise RuntimeError(f"only {int(sel.sum())} surface nodes found on the ball of radius {R:g} m")
        e = 0.5 * K[sel] * R - 1.0
        rms = float(math.sqrt(np.mean(e * e)))
        out.append(dict(quantity=name, value=float(np.mean(0.5 * K[sel] * R)), reference=1.0, rel_error=rms,
                        signed_error=rms, tolerance=0.5 * (D_OVER_H * h / R) ** 2, min_order=1.0))
    return out
