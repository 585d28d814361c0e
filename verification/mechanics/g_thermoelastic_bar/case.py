"""Case g: a heated bar constrained at both ends carries the thermal stress -E alpha dT."""

import math

import numpy as np

import hotm_mechanics as hm
from hotm_results import read_material_points, snapshots

NAME = "g_thermoelastic_bar"
LX, W = 4.0e-4, 2.0e-4
ALPHA, T_REF, DT_HEAT = 1.0e-5, 293.15, 10.0
X = ALPHA * DT_HEAT
SIGMA = -hm.E_YOUNG * X * (1.0 - 2.353 * X)   # docs/mechanics_materials.md: relative correction -2.35 x
PERIODS = 2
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
Tolerance 2% at the finest resolution. The static state is homogeneous and the corrected gradients reproduce it
exactly (case b); what remains is the time average of the vibration. The continuum modes are odd harmonics of
1/T1 and average out exactly over whole periods; the discrete ones are slower by O((k h)^2): the fundamental's
k1 h = pi h / (2 W) = 0.39 at h = W/4 gives a relative frequency error ~ (k1 h)^2 / 24 = 0.6%, and the average of
its cosine over two periods then leaves ~ 0.6% of its amplitude (8/pi^2 of the swing |sigma|); 2% leaves room for
the higher modes (weights 1/(2n - 1)^2). Expected order 2; asserted minimum 1.5."""


def resolutions(level):
    hs = [1.0e-4, 1.0e-4 / math.sqrt(2.0), 5.0e-5]
    return hs + ([5.0e-5 / math.sqrt(2.0)] if level == "long" else [])


def write_input(h, run_dir, path):
    lo, up = [0.0, 0.0, 0.0], [LX, W, W]
    bcs = [hm.face_bc("End_lo", lo, up, h, "-x", "x"), hm.face_bc("End_hi", lo, up, h, "+x", "x"),
           hm.face_bc("Roller_y", lo, up, h, "-y", "y"), hm.face_bc("Roller_z", lo, up, h, "-z", "z")]
    hm.box_input(path, run_dir, lower=lo, upper=up, h=h, rho=hm.RHO, model=hm.elastic_model(ALPHA, T_REF), bcs=bcs,
                 initial_temperature=T_REF + DT_HEAT, final_time=PERIODS * T1, fields_step_interval=1,
                 history_interval=1000000, comment="case g_thermoelastic_bar")


def evaluate(run_dir, h):
    hm.check_ranks(run_dir)
    snaps = snapshots(run_dir)
    ts = np.array([s[2] for s in snaps])
    if abs(ts[-1] - PERIODS * T1) > 1e-9 * T1:
        raise RuntimeError(f"the last snapshot is at {ts[-1]:g} s, not {PERIODS * T1:g} s")
    acc, prev = None, None
    for i in range(len(ts)):
        s = read_material_points(run_dir, i, fields=["stress"])["stress"].reshape(-1, 9)[:, 0]
        if prev is not None:
            acc = acc + 0.5 * (ts[i] - ts[i - 1]) * (s + prev)
        else:
            acc = np.zeros_like(s)
        prev = s
    sxx = acc / ts[-1]
    X0 = read_material_points(run_dir, 0, fields=["stress"])["position"][:, 0]
    err = float(np.sqrt(np.mean((sxx - SIGMA) ** 2))) / abs(SIGMA)
    profile = dict(x=X0 * 1e6, y=sxx, x_ref=np.array([0.0, LX * 1e6]), y_ref=np.array([SIGMA, SIGMA]),
                   y_exact=np.full_like(sxx, SIGMA), xlabel="X (um)", ylabel="time-averaged sigma_xx (Pa)",
                   title="thermal stress of the constrained bar", label="HOTM points", label_ref="exact",
                   error_label="HOTM - exact (Pa)")
    return [dict(quantity="axial_stress", value=float(np.mean(sxx)), reference=SIGMA, rel_error=err,
                 tolerance=0.02, min_order=1.5, profile=profile)]
