"""Case e: the slowest shear mode of a viscous liquid layer decays at the analytic rate."""

import math

import numpy as np

import hotm_mechanics as hm

NAME = "e_viscous_shear"
H = 1.0e-3           # m, layer depth
VISC = 1.0           # Pa s
K_LIQ = 1.0e6        # Pa (sound speed 31.6 m/s: the isochoric shear flow does not depend on it)
U0 = 0.01            # m/s
LAMBDA1 = VISC / hm.RHO * (math.pi / (2.0 * H)) ** 2   # 1/s, decay rate of the velocity of mode 1
FIT = (0.4, 1.0)     # window in lambda1 t

DESCRIPTION = f"""\
A Newtonian liquid layer [0, 2h]^2 x [0, {H * 1e3:g}] mm (rho {hm.RHO:g} kg/m^3, viscosity {VISC:g} Pa s, K =
{K_LIQ:g} Pa), no slip on its base, a free top, moving at u_x = {U0:g} m/s at t = 0. The faces normal to x have
v_z = 0 and those normal to y v_y = 0, which supply the shear traction sigma_zx and the plane constraint of the
one-dimensional flow u_x(z, t), the first Stokes problem on a finite layer: u = sum_n a_n sin(k_n z)
exp(-lambda_n t), k_n = (2n - 1) pi / (2 H), lambda_n = (nu / rho) k_n^2. The kinetic energy is sum_n c_n
exp(-2 lambda_n t) with c_n proportional to (2n - 1)^-2, so it decays at 2 lambda_1 once the higher modes are gone.
No artificial viscosity, CFL 0.3. (The first runs, on the mechanics as first written, went unstable at h = H/12
when 2h wide, also at CFL 0.1: the asymmetric stiffness that verification/README.md, "History", and
docs/mechanics.md describe.)

- `decay_rate`: -1/2 of the least-squares slope of log KE over lambda_1 t in [{FIT[0]:g}, {FIT[1]:g}], against
  lambda_1 = {LAMBDA1:.6g} 1/s."""

PARAMETERS = {"liquid": f"rho {hm.RHO:g}, viscosity {VISC:g} Pa s, K {K_LIQ:g} Pa",
              "time": f"{FIT[1]:g} / lambda_1 at the stable step (CFL 0.3)", "h": "H/6, H/8.5, H/12 (long: H/17)"}

JUSTIFICATION = f"""\
Tolerance 2% at every resolution: the issue's requirement. The window starts at lambda_1 t = {FIT[0]:g}, where
mode 2 (9 lambda_1) carries (1/9) exp(-16 x {FIT[0]:g}) = 1.9e-4 of the kinetic energy and shifts the log slope by at
most 8 x 1.9e-4 = 1.5e-3 relative: small against 2%. Expected order 2: the discrete eigenvalue of a smooth mode
of a linearly consistent Galerkin scheme has an O(h^2) error, and the explicit step, limited by the viscous bound
rho h^2 / (2 nu), adds an O(dt) = O(h^2) one. The order is reported, not asserted: the window's contamination
bound 1.5e-3 (above, independent of h) is of the size of the O(h^2) error at the two finer CI resolutions (1.2% at
H/6 scales to 0.6% and 0.3%), so their errors may take either sign, and an order through a sign change is
cancellation, not convergence (the driver fails it). Asserting the order needs a start with mode 1 alone (an
initial velocity u_x = U0 sin(pi z / 2H), which the inputs cannot prescribe yet) or the long level's finer h."""


def resolutions(level):
    hs = [H / 6.0, H / (6.0 * math.sqrt(2.0)), H / 12.0]
    return hs + ([H / (12.0 * math.sqrt(2.0))] if level == "long" else [])


def write_input(h, run_dir, path):
    w = 2.0 * h
    lo, up = [0.0, 0.0, 0.0], [w, w, H]
    bcs = [hm.face_bc("Base", lo, up, h, "-z", "xyz"),
           hm.face_bc("X_lo", lo, up, h, "-x", "z"), hm.face_bc("X_hi", lo, up, h, "+x", "z"),
           hm.face_bc("Y_lo", lo, up, h, "-y", "y"), hm.face_bc("Y_hi", lo, up, h, "+y", "y")]
    model = {"Type": "Newtonian Liquid", "Bulk Modulus": K_LIQ, "Viscosity": VISC}
    hm.box_input(path, run_dir, lower=lo, upper=up, h=h, rho=hm.RHO, model=model, bcs=bcs,
                 initial_velocity=[U0, 0.0, 0.0], final_time=FIT[1] / LAMBDA1, comment="case e_viscous_shear")


def evaluate(run_dir, h):
    hm.check_ranks(run_dir)
    th = hm.history(run_dir)
    t, ke = th["time_s"], th["kinetic_energy_J"]
    slope, n = hm.loglinear_rate(t, ke, FIT[0] / LAMBDA1, FIT[1] / LAMBDA1)
    rate = -0.5 * slope
    tt = np.linspace(0.0, t[-1], 200)
    ks = [(2 * n_ - 1) * math.pi / (2 * H) for n_ in range(1, 60)]
    ke_ref = sum(math.exp(0) * (1.0 / (2 * i + 1) ** 2) * np.exp(-2 * VISC / hm.RHO * k * k * tt)
                 for i, k in enumerate(ks))
    ke_ref *= ke[0] / ke_ref[0]
    profile = dict(x=t * LAMBDA1, y=ke / ke[0], x_ref=tt * LAMBDA1, y_ref=ke_ref / ke_ref[0], xlabel="lambda_1 t",
                   ylabel="KE / KE(0)", title="kinetic energy of the layer", label="HOTM",
                   label_ref="exact series (scaled to KE(0))")
    return [dict(quantity="decay_rate", value=rate, reference=LAMBDA1, tolerance=0.02, min_order=None,
                 asserted_at="every", profile=profile)]
