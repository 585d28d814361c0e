"""Case c: linear and angular momentum of a free, vibrating, translating body are conserved to round-off."""

import math

import numpy as np

import hotm_mechanics as hm
from hotm_results import snapshots

NAME = "c_momentum"
LO, UP = [0.0, 0.0, 0.0], [4.0e-4, 3.0e-4, 2.0e-4]
ALPHA, T_REF, DT_HEAT = 1.0e-5, 293.15, 100.0
V0 = (0.01, 0.02, 0.0)
N_STEPS = 150

DESCRIPTION = f"""\
A free block (no boundary condition, no gravity) [0, 400] x [0, 300] x [0, 200] um, Thermo Elastic, starting at
T_ref + {DT_HEAT:g} K (a uniform thermal pressure that sets it vibrating) and with the uniform velocity {V0} m/s,
{N_STEPS} steps, no artificial viscosity. No external force acts, so the total linear momentum and the angular
momentum about the origin are constants. Central differences conserve P = sum_a m_a v_a and L = sum_a m_a x_a(t_n)
x v_a(t_n+1/2) exactly if the internal forces sum to zero and exert no torque, and the nodal masses do not change.

- `linear_momentum`: value = P_x at the end (time_history.csv), reference P_x(0); rel_error = max over steps
  |P(t) - P(0)| / |P(0)|.
- `angular_momentum`: L from the nodes' mass, position and velocity in fields.h5 (10 snapshots); value = L_z at the
  end, reference L_z(0); rel_error = max over snapshots |L - L(0)| / |L(0)|."""

PARAMETERS = {"material": f"rho {hm.RHO:g}, K {hm.K_BULK:g} Pa, nu {hm.POISSON:g}, alpha {ALPHA:g} 1/K",
              "steps": f"{N_STEPS}", "h": "100, 70.7, 50 um (long: 35.4 um)"}

JUSTIFICATION = """\
Tolerance 1e-10 at every resolution: round-off. Each step adds forces whose impulse dt |f| is at most of the size
of the vibration momentum, which here is below the translation momentum; the sums over n nodes (< 2000) round to
n eps of their terms, so after N = 150 steps the drift is bounded by N n eps ~ 150 x 2000 x 1.1e-16 = 3e-11 of
|P(0)| even if every rounding error had the same sign. No order (not a discretisation error)."""


def resolutions(level):
    hs = [1.0e-4, 1.0e-4 / math.sqrt(2.0), 5.0e-5]
    return hs + ([5.0e-5 / math.sqrt(2.0)] if level == "long" else [])


def write_input(h, run_dir, path):
    hm.box_input(path, run_dir, lower=LO, upper=UP, h=h, rho=hm.RHO, model=hm.elastic_model(ALPHA, T_REF),
                 initial_velocity=list(V0), initial_temperature=T_REF + DT_HEAT, final_time=1.0, max_steps=N_STEPS,
                 fields_step_interval=N_STEPS // 10, comment="case c_momentum")


def evaluate(run_dir, h):
    hm.check_ranks(run_dir)
    th = hm.history(run_dir)
    if int(th["step"][-1]) != N_STEPS:
        raise RuntimeError(f"the run took {int(th['step'][-1])} steps, {N_STEPS} were asked for")
    P = np.stack([th[f"momentum_{c}_kg_m_per_s"] for c in "xyz"], axis=1)
    err_p = float(np.max(np.linalg.norm(P - P[0], axis=1)) / np.linalg.norm(P[0]))
    Ls = [hm.node_angular_momentum(run_dir, i)[0] for i in range(len(snapshots(run_dir)))]
    if len(Ls) < 10:
        raise RuntimeError(f"only {len(Ls)} snapshots in fields.h5")
    L0 = Ls[0]
    err_l = float(max(np.linalg.norm(L - L0) for L in Ls) / np.linalg.norm(L0))
    t = th["time_s"]
    profile = dict(x=t * 1e6, y=np.linalg.norm(P - P[0], axis=1) / np.linalg.norm(P[0]), x_ref=t * 1e6,
                   y_ref=np.zeros_like(t), xlabel="t (us)", ylabel="|P(t) - P(0)| / |P(0)|",
                   title="linear momentum drift", label="HOTM", label_ref="exact: 0")
    return [dict(quantity="linear_momentum", value=float(P[-1, 0]), reference=float(P[0, 0]), rel_error=err_p,
                 tolerance=1e-10, min_order=None, asserted_at="every", profile=profile),
            dict(quantity="angular_momentum", value=float(Ls[-1][2]), reference=float(L0[2]), rel_error=err_l,
                 tolerance=1e-10, min_order=None, asserted_at="every")]
