"""Case g: a heated bar constrained at both ends carries the thermal stress -E alpha dT."""

import math

import numpy as np

import hotm_mechanics as hm

NAME = "g_thermoelastic_bar"
LX, W = 4.0e-4, 2.0e-4
ALPHA, T_REF, DT_HEAT = 1.0e-5, 293.15, 10.0
X = ALPHA * DT_HEAT
SIGMA = -hm.E_YOUNG * X * (1.0 - 2.353 * X)   # docs/mechanics_materials.md: relative correction -2.35 x
PERIODS = 8
T1 = 4.0 * W / hm.C_LONG   # period of the lateral (fixed-free, uniaxial strain) vibration

DESCRIPTION = f"""\
A bar [0, {LX * 1e6:g}] x [0, {W * 1e6:g}]^2 um (Thermo Elastic, alpha = {ALPHA:g} 1/K) at T_ref + {DT_HEAT:g} K, no
thermal solver. Its ends x = 0 and x = L have u_x = 0, the faces y = 0 and z = 0 rollers, the faces y = W and
z = W free. The static state is homogeneous: free lateral expansion, sigma_xx = -E alpha dT (1 - 2.353 alpha dT)
= {SIGMA:.6g} Pa (the Hencky model's uniaxial-stress value, docs/mechanics_materials.md), the other components 0.
At t = 0 the bar is at F = I under the thermal pressure, so it vibrates laterally: u_y(y, t) and u_z(z, t) are
fixed-free waves at c = sqrt((K + 4/3 mu)/rho), period T1 = 4 W / c, whose time average over whole periods is the
static state. The case averages sigma_xx of every point over {PERIODS} periods (fields.h5 every step); no
artificial viscosity.

- `axial_stress`: value = the mean over points of the time-averaged sigma_xx, reference sigma above; rel_error =
  RMS over points of the averaged sigma_xx - sigma, divided by |sigma|."""

PARAMETERS = {"material": f"E {hm.E_YOUNG:g} Pa, nu {hm.POISSON:g}, alpha {ALPHA:g} 1/K", "dT": f"{DT_HEAT:g} K",
              "time": f"{PERIODS} lateral periods 4 W / c", "h": "100, 70.7, 50 um (long: 35.4 um)"}

JUSTIFICATION = """\
Tolerance 2% at every resolution, no order. The static state is homogeneous, in the discrete space, and kept exactly
by the corrected gradients (case b: 3e-9), so there is no discretisation error to converge; what remains is the
time average of the vibration. Every mode contributes a_n cos(omega_n t) to a point's stress, and its average over
[0, T] is at most |a_n| / (omega_n T) <= |a_n| / (2 pi N) for T = N T1 and omega_n >= 2 pi / T1 (no discrete mode is
slower than the continuum's fundamental by much: case a's wave speed is within 1%). The amplitudes sum to the swing
of the stress about its static value, which is |sigma| here (sigma_xx starts at -3 K alpha dT = 2 sigma), so with
N = 8 periods the residual is at most |sigma| / (16 pi) = 2.0% of |sigma|. (With N = 2 the same bound is 8%; 4.5-6%
was measured at W = 2h..4h, and the lateral period was measured 10% shorter than 4 W / c at W = 4h.)"""


def resolutions(level):
    hs = [1.0e-4, 1.0e-4 / math.sqrt(2.0), 5.0e-5]
    return hs + ([5.0e-5 / math.sqrt(2.0)] if level == "long" else [])


def write_input(h, run_dir, path):
    lo, up = [0.0, 0.0, 0.0], [LX, W, W]
    bcs = [hm.face_bc("End_lo", lo, up, h, "-x", "x"), hm.face_bc("End_hi", lo, up, h, "+x", "x"),
           hm.face_bc("Roller_y", lo, up, h, "-y", "y"), hm.face_bc("Roller_z", lo, up, h, "-z", "z")]
    hm.box_input(path, run_dir, lower=lo, upper=up, h=h, rho=hm.RHO, model=hm.elastic_model(ALPHA, T_REF), bcs=bcs,
                 initial_temperature=T_REF + DT_HEAT, final_time=PERIODS * T1, fields_step_interval=1,
                 comment="case g_thermoelastic_bar")


def evaluate(run_dir, h):
    hm.check_ranks(run_dir)
    X0, sxx, n = hm.time_average_point_field(run_dir, "stress", 0, PERIODS * T1)
    X0 = X0[:, 0]
    err = float(np.sqrt(np.mean((sxx - SIGMA) ** 2))) / abs(SIGMA)
    profile = dict(x=X0 * 1e6, y=sxx, x_ref=np.array([0.0, LX * 1e6]), y_ref=np.array([SIGMA, SIGMA]),
                   y_exact=np.full_like(sxx, SIGMA), xlabel="X (um)", ylabel="time-averaged sigma_xx (Pa)",
                   title="thermal stress of the constrained bar", label="HOTM points", label_ref="exact",
                   error_label="HOTM - exact (Pa)")
    return [dict(quantity="axial_stress", value=float(np.mean(sxx)), reference=SIGMA, rel_error=err,
                 tolerance=0.02, min_order=None, asserted_at="every", profile=profile)]
