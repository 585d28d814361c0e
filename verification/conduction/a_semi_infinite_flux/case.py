"""Case a: a column under a constant surface flux (semi-infinite solid, finite depth, adiabatic bottom)."""

import math
import os

import numpy as np

import hotm_analytic as A
from hotm_inputs import hotm_parameter_allowed, render_template, refinement_series
from hotm_results import read_material_points

NAME = "a_semi_infinite_flux"

K, RHO, C = 20.0, 8000.0, 500.0          # W/(m K), kg/m^3, J/(kg K)
ALPHA = K / (RHO * C)                    # 5e-6 m^2/s
Q = 1.0e7                                # W/m^2 into the top face
T0 = 300.0                               # K
T_END = 1.0e-3                           # s
DEPTH = 300.0e-6                         # m: 4.2 diffusion lengths sqrt(alpha t) = 70.7 um
WIDTH_OVER_H = 4.0                       # cross-section (4h x 4h): the meshes are similar to each other
H_COARSE = 20.0e-6
STEPS_COARSE = 25                        # BDF2 steps at H_COARSE; dt is proportional to h
INTERIOR_DEPTH = 20.0e-6                 # the interior norm leaves out the top 20 um (a fixed subdomain)
ELL = math.sqrt(ALPHA * T_END)

DESCRIPTION = f"""\
A column [0, 4h]^2 x [-D, 0] (D = {DEPTH * 1e6:.0f} um) of a constant-property solid at T0 = {T0:g} K receives
a constant flux q = {Q:g} W/m^2 on its top face z = 0 from t = 0 ("Prescribed Flux", Normal Direction {{0, 0, 1}},
Projected Area); every other face is adiabatic (natural boundary condition). The problem is one-dimensional.
The exact solution for the finite depth with an adiabatic bottom (method of images, C&J sec. 2.9/3.3) is
`hotm_analytic.semi_infinite_flux(x, t, q, k, alpha, depth=D)`, x = -z the depth. It is compared with the
temperature rise T - T0 at the material points (the LME field sum_a N_a T_a) at t = {T_END * 1e3:g} ms:

- `rise_l2`: value = ||T - T0||, reference = ||T_exact - T0|| (volume-weighted L2 norms over all material
  points), rel_error = ||T - T_exact|| / ||T_exact - T0||;
- `rise_l2_interior`: the same over the points deeper than {INTERIOR_DEPTH * 1e6:g} um (a fixed subdomain);
- `surface_rise`: mean rise of the material points of the top layer (depth < h/2) against the mean of the
  exact rise at the same points; the exact surface value is 2 q sqrt(alpha t / pi) / k = \
{2 * Q * math.sqrt(ALPHA * T_END / math.pi) / K:.4f} K.

Time integration: BDF2 with dt proportional to h ({STEPS_COARSE} steps at h = {H_COARSE * 1e6:g} um), so that
its O(dt^2) error scales like the O(h^2) spatial error and stays far below it."""

PARAMETERS = {
    "k, rho, c": f"{K:g} W/(m K), {RHO:g} kg/m^3, {C:g} J/(kg K) (alpha = {ALPHA:g} m^2/s)",
    "flux q": f"{Q:g} W/m^2 on z = 0",
    "column": f"4h x 4h x {DEPTH * 1e6:g} um",
    "final time": f"{T_END:g} s (sqrt(alpha t) = {ELL * 1e6:.1f} um)",
    "time integrator": "BDF2, steps = round(25 * 20 um / h)",
    "linear / Newton tolerance": "CG 1e-13, Newton 1e-11",
}

JUSTIFICATION = """\
Tolerance 1% for each quantity at the finest CI resolution h = 10 um (h / sqrt(alpha t) = 0.14, seven elements
per diffusion length), where 0.20% (`rise_l2`), 0.24% (`rise_l2_interior`) and 0.12% (`surface_rise`) are
measured with the default (variationally consistent) correction: a second-order method leaves a few tenths of a percent at this h/sqrt(alpha t), so 1% fails a wrong
flux, capacity or conductivity (each is a percent-level error) but not the discretisation. The BDF2 time error is
2.4e-4 at h = 20 um and 6.0e-5 at 10 um (L2, against dt/4; measured before the integration correction): of
the same order h^2 and 3% of the spatial error.
Orders (least squares over 20/14/10 um): 2.10 over all points, 2.07 over the interior (depth >= 20 um), 2.41 for
the top-layer mean; the two norms are asserted at >= 1.8 (the smooth solution, second-order expectation). The
top-layer mean's order is reported only: it is a mean over a layer whose thickness is h/2.
Before the integration correction ("Integration Correction" "None") the norm over all points converged at only
1.40 (0.52% at 10 um): the one-point quadrature does not satisfy the discrete divergence theorem, so a layer
about one element thick under the heated face carried a pointwise error scattering by ~1% of the rise and
shrinking like h (verification/README.md, case h)."""


def resolutions(level):
    return refinement_series(H_COARSE, level)


def steps(h):
    return int(round(STEPS_COARSE * H_COARSE / h))


def write_input(h, run_dir, path):
    if not hotm_parameter_allowed("Time Integrator", "BDF2"):
        raise RuntimeError("this case needs the Thermal Solver's 'Time Integrator' = 'BDF2' (not in this hotm)")
    w = WIDTH_OVER_H * h
    render_template(os.path.join(os.path.dirname(__file__), "input.xml.in"), path,
                    LOWER=[0.0, 0.0, -DEPTH], UPPER=[w, w, 0.0], H=h, RHO=RHO, C=C, K=K, T0=T0, FLUX=Q,
                    INTEGRATOR="BDF2", FINAL_TIME=T_END, DT=T_END / steps(h), RUN_DIR=run_dir)


def evaluate(run_dir, h):
    mp = read_material_points(run_dir, -1, fields=["temperature", "volume"])
    t = mp["time"]
    if abs(t - T_END) > 1e-9 * T_END:
        raise RuntimeError(f"last snapshot at t = {t} s, expected {T_END} s")
    depth = -mp["position"][:, 2]
    V = mp["volume"]
    sim = mp["temperature"] - T0
    ref = A.semi_infinite_flux(depth, t, Q, K, ALPHA, depth=DEPTH)

    def l2(f, mask=slice(None)):
        return math.sqrt(float(np.sum(V[mask] * f[mask] ** 2)))

    xs = np.linspace(0.0, DEPTH, 400)
    profile = dict(x=depth * 1e6, y=sim, x_ref=xs * 1e6, y_ref=A.semi_infinite_flux(xs, t, Q, K, ALPHA, depth=DEPTH),
                   xlabel="depth below the heated face (um)", ylabel="T - T0 (K)",
                   title=f"temperature rise at t = {t * 1e3:g} ms, all material points",
                   label="HOTM material points", label_ref="exact (finite depth, adiabatic bottom)",
                   y_exact=ref, error_label="HOTM - exact (K)")
    inner = depth >= INTERIOR_DEPTH
    top = depth < 0.5 * h
    if top.sum() < 4:
        raise RuntimeError(f"only {int(top.sum())} material points in the top layer")
    return [
        dict(quantity="rise_l2", value=l2(sim), reference=l2(ref), rel_error=l2(sim - ref) / l2(ref),
             tolerance=0.01, min_order=1.8, profile=profile),
        dict(quantity="rise_l2_interior", value=l2(sim, inner), reference=l2(ref, inner),
             rel_error=l2(sim - ref, inner) / l2(ref, inner), tolerance=0.01, min_order=1.8),
        dict(quantity="surface_rise", value=float(np.mean(sim[top])), reference=float(np.mean(ref[top])),
             tolerance=0.01, min_order=None),
    ]
