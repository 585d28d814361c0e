"""Case b: the mechanical patch test: a homogeneous stress state is kept exactly."""

import math

import numpy as np

import hotm_mechanics as hm
from hotm_results import read_material_points, read_nodes, snapshots

NAME = "b_patch_test"
LX, LY, LZ = 4.0e-4, 3.0e-4, 2.0e-4
ALPHA, T_REF, DT_HEAT = 1.0e-5, 293.15, 100.0
V0 = (0.02, -0.01, 0.015)   # m/s, the block's uniform translation
N_STEPS = 200

THETA = (1.0 + ALPHA * DT_HEAT) ** 6
P_EXACT = 0.5 * hm.K_BULK * (1.0 - THETA)   # mean stress at J = 1 (Thermo Elastic, docs/mechanics_materials.md)

DESCRIPTION = f"""\
A block [0, {LX * 1e6:g}] x [0, {LY * 1e6:g}] x [0, {LZ * 1e6:g}] um (Thermo Elastic, alpha = {ALPHA:g} 1/K) at
T = T_ref + {DT_HEAT:g} K, every surface node prescribed to the uniform velocity {V0} m/s and the body starting
with that velocity: the exact solution is the rigid translation x = X + v t with F = I and the uniform stress
sigma = p I, p = K/2 (1 - Theta) = {P_EXACT:.6g} Pa (Theta = (1 + alpha dT)^6). A uniform stress must load only
the boundary nodes (the patch test of the internal forces, which the corrected gradients pass), so the interior
nodes must keep the velocity exactly while the configuration moves and is reconnected every step ({N_STEPS} steps,
CFL 0.3, no artificial viscosity).

- `mean_stress`: value = the mean of sigma_zz over the material points at the end, reference p; rel_error = the
  largest |sigma_ij - p delta_ij| over all points and components, divided by |p| (the patch-test error).
- `node_velocity`: value = the mean z velocity of the nodes at the end, reference {V0[2]:g} m/s; rel_error = the
  largest |v_a - v0| over nodes and components, divided by the velocity a violation would produce, |p| / (rho c)
  (the particle velocity of a stress wave of amplitude p)."""

PARAMETERS = {"material": f"rho {hm.RHO:g}, K {hm.K_BULK:g} Pa, nu {hm.POISSON:g}, alpha {ALPHA:g} 1/K",
              "load": f"T - T_ref = {DT_HEAT:g} K, p = {P_EXACT:.6g} Pa", "steps": f"{N_STEPS}",
              "h": "100, 70.7, 50 um (long: 35.4 um)"}

CG_TOL = 1e-8  # Mechanics/Correction Tolerance of the runs

JUSTIFICATION = """\
Tolerance 1e-6 at every resolution (both quantities): with the corrected gradients the internal forces of a uniform
stress vanish at interior nodes up to the correction's own solve, a CG to the input's Mechanics/Correction
Tolerance, set to 1e-8 here (the default 1e-4 would bound the patch test at ~1e-4 only; the case tests the method,
not the default), so the interior nodes see a residual force of at most ~1e-8 of the boundary load. Its response over the run is bounded by the static response times the dynamic amplification 2 (an
undamped step load), i.e. a stress and a velocity error of order 2e-8 of the scales |p| and |p|/(rho c); 1e-6 leaves
a factor 50 for the max-over-points norm against the CG's 2-norm. No order (not a discretisation error).
The stress model itself is exact at F = I (the material-point tests: 1e-14). Rank agreement: the values are
the exact state plus round-off."""


def resolutions(level):
    hs = [1.0e-4, 1.0e-4 / math.sqrt(2.0), 5.0e-5]
    return hs + ([5.0e-5 / math.sqrt(2.0)] if level == "long" else [])


def write_input(h, run_dir, path):
    lo, up = [0.0, 0.0, 0.0], [LX, LY, LZ]
    bcs = [("AllSurface", "xyz", list(V0), [-1.0, -1.0, -1.0], [1.0, 1.0, 1.0])]
    hm.box_input(path, run_dir, lower=lo, upper=up, h=h, rho=hm.RHO, model=hm.elastic_model(ALPHA, T_REF),
                 bcs=bcs, initial_velocity=list(V0), initial_temperature=T_REF + DT_HEAT, final_time=1.0,
                 max_steps=N_STEPS, comment="case b_patch_test",
                 mechanics_extra={"Correction Tolerance": CG_TOL})


def evaluate(run_dir, h):
    hm.check_ranks(run_dir)
    th = hm.history(run_dir)
    if int(th["step"][-1]) != N_STEPS:
        raise RuntimeError(f"the run took {int(th['step'][-1])} steps, {N_STEPS} were asked for")
    mp = read_material_points(run_dir, -1, fields=["stress"])
    s = mp["stress"].reshape(-1, 9)
    err_s = float(np.max(np.abs(s - P_EXACT * np.array([1, 0, 0, 0, 1, 0, 0, 0, 1.0])))) / abs(P_EXACT)
    nd = read_nodes(run_dir, -1, fields=["velocity"])
    v = nd["velocity"]
    v_scale = abs(P_EXACT) / (hm.RHO * hm.C_LONG)
    err_v = float(np.max(np.abs(v - np.array(V0)))) / v_scale
    return [dict(quantity="mean_stress", value=float(np.mean(s[:, 8])), reference=P_EXACT, rel_error=err_s,
                 tolerance=1e-6, min_order=None, asserted_at="every"),
            dict(quantity="node_velocity", value=float(np.mean(v[:, 2])), reference=V0[2], rel_error=err_v,
                 tolerance=1e-6, min_order=None, asserted_at="every")]
