"""Case f: an elastic column under gravity on a fixed base: the analytic static stress."""

import math

import numpy as np

import hotm_mechanics as hm

NAME = "f_gravity_static"
L = 1.0e-3
G = 1500.0           # m/s^2 (rho g L / M = 6e-5: small strain)
PERIODS = 2
T1 = 4.0 * L / hm.C_LONG   # fundamental period of the fixed-free column

DESCRIPTION = f"""\
A column [0, 4h]^2 x [0, {L * 1e3:g}] mm (Thermo Elastic as case a) with rollers on its sides, a fixed base and a
free top, under gravity {G:g} m/s^2 switched on at t = 0. The static solution (uniaxial strain) is sigma_zz = -rho g
(L - Z). Without damping the column oscillates about it; the modes of a fixed-free column have the frequencies
(2n - 1) omega_1, so the time average over whole periods T1 = 4 L / c is the static state. The case averages the
stress of every material point over {PERIODS} periods (fields.h5 written every step, trapezoidal rule). No
artificial viscosity (with it the column damped too slowly to reach the static state: 0.58 -> 0.38 of the
error in 8 periods at h = L/8, and on the mechanics as first written it went unstable on a column 2h wide; see
verification/README.md, "History").

- `stress_l2`: value = the time-averaged sigma_zz at the points nearest the base (Z < h), mean; reference the
  exact mean there; rel_error = RMS over all points of the averaged sigma_zz - (-rho g (L - Z)), divided by rho g L."""

PARAMETERS = {"material": f"rho {hm.RHO:g}, K {hm.K_BULK:g} Pa, nu {hm.POISSON:g}", "gravity": f"{G:g} m/s^2",
              "time": f"{PERIODS} periods 4 L / c", "h": "L/5.66, L/8, L/11.3 (long: L/16, L/22.6)"}

JUSTIFICATION = """\
Tolerance h/L at the finest CI resolution (1/11.3 = 8.8%; kept at the long level): a one-point stress of a linearly consistent approximation
of the quadratic static displacement is exact up to the stress's variation over a point's cell, |sigma'| h = rho
g h, i.e. h/L of the scale rho g L. The averaging adds the dispersion of the discrete frequencies (O(h^2)).
Expected order 1; asserted minimum 0.8 (1 less 0.2 for a three-point fit). Geometric non-linearity: strains
6e-5, far below."""


def resolutions(level):
    hs = [L / (4.0 * math.sqrt(2.0)), L / 8.0, L / (8.0 * math.sqrt(2.0))]
    return hs + ([L / 16.0, L / (16.0 * math.sqrt(2.0))] if level == "long" else [])


def write_input(h, run_dir, path):
    w = 4.0 * h
    lo, up = [0.0, 0.0, 0.0], [w, w, L]
    bcs = hm.roller_sides(lo, up, h) + [hm.face_bc("Base", lo, up, h, "-z", "xyz")]
    hm.box_input(path, run_dir, lower=lo, upper=up, h=h, rho=hm.RHO, model=hm.elastic_model(), bcs=bcs,
                 gravity=[0.0, 0.0, -G], final_time=PERIODS * T1, fields_step_interval=1,
                 comment="case f_gravity_static")


def evaluate(run_dir, h):
    hm.check_ranks(run_dir)
    X0, szz, n = hm.time_average_point_field(run_dir, "stress", 8, PERIODS * T1)
    Z = X0[:, 2]
    ref = -hm.RHO * G * (L - Z)
    scale = hm.RHO * G * L
    base = Z < h
    err = float(np.sqrt(np.mean((szz - ref) ** 2))) / scale
    profile = dict(x=Z * 1e3, y=szz, x_ref=np.array([0.0, L * 1e3]), y_ref=np.array([-scale, 0.0]), y_exact=ref,
                   xlabel="Z (mm)", ylabel="time-averaged sigma_zz (Pa)", title="static stress", label="HOTM points",
                   label_ref="exact", error_label="HOTM - exact (Pa)")
    return [dict(quantity="stress_l2", value=float(np.mean(szz[base])), reference=float(np.mean(ref[base])),
                 rel_error=err, tolerance=h_finest_over_l(), min_order=0.8, profile=profile)]


def h_finest_over_l():
    return resolutions("ci")[-1] / L
