"""Case b: the mechanical patch test: a homogeneous stress state is kept exactly."""

import math

import numpy as np

import hotm_mechanics as hm
from hotm_results import read_material_points, read_nodes, snapshots

NAME = "b_patch_test"
LX, LY, LZ = 4.0e-4, 3.0e-4, 2.0e-4
ALPHA, T_REF, DT_HEAT = 1.0e-5, 293.15, 100.0
V0 = (0.02, -0.01, 0.015)   # m/s, the block's translation
# 1/s, the velocity gradient of the homogeneous motion (stretch, shear and spin; row by row, G_ij = dv_i/dX_j)
G = np.array([[150.0, 60.0, 0.0], [20.0, -80.0, 40.0], [0.0, -50.0, 30.0]])
N_STEPS = 200

THETA = (1.0 + ALPHA * DT_HEAT) ** 6
P_EXACT = 0.5 * hm.K_BULK * (1.0 - THETA)   # mean stress at J = 1 (Thermo Elastic, docs/mechanics_materials.md)


def exact_stress(t):
    """The Thermo Elastic Cauchy stress at F = I + t G (docs/mechanics_materials.md: sigma = p I + 2 mu dev e / J,
    p = K/2 (J - Theta/J), e = 1/2 log(F F^T))."""
    F = np.eye(3) + t * G
    J = float(np.linalg.det(F))
    w, Q = np.linalg.eigh(F @ F.T)
    e = 0.5 * (Q * np.log(w)) @ Q.T
    dev = e - np.trace(e) / 3.0 * np.eye(3)
    return 0.5 * hm.K_BULK * (J - THETA / J) * np.eye(3) + 2.0 * hm.MU * dev / J

DESCRIPTION = f"""\
A block [0, {LX * 1e6:g}] x [0, {LY * 1e6:g}] x [0, {LZ * 1e6:g}] um (Thermo Elastic, alpha = {ALPHA:g} 1/K) at
T = T_ref + {DT_HEAT:g} K, every surface node prescribed to the affine velocity v(X) = v0 + G X (v0 = {V0} m/s, G
= {G.tolist()} 1/s: stretch, shear and spin) and every node starting with it: the exact solution is the homogeneous
motion x = X + t (v0 + G X), F = I + t G (strains of 0.5-1% at the end), with each node at constant velocity and
the uniform stress of the Thermo Elastic model at F (its thermal part p = K/2 (1 - Theta) = {P_EXACT:.6g} Pa at
J = 1, Theta = (1 + alpha dT)^6). A uniform stress must load only the boundary nodes (the patch test of the
internal forces, which the corrected gradients pass), and dF must be exact for a linear motion (their linear
consistency), so the interior nodes must keep their velocity exactly while the configuration deforms and is
reconnected every step ({N_STEPS} steps, CFL 0.3, no artificial viscosity).

- `mean_stress`: value = the mean of sigma_zz over the material points at the end, reference the exact sigma_zz;
  rel_error = the largest |sigma_ij - sigma_exact,ij| over all points and components, divided by the largest
  |sigma_exact,ij| (the patch-test error).
- `node_velocity`: value = the mean z velocity of the nodes at the end, reference the exact mean; rel_error = the
  largest |v_a - v0 - G X_a| over nodes and components, divided by the velocity a violation would produce,
  |p| / (rho c) (the particle velocity of a stress wave of amplitude p)."""

PARAMETERS = {"material": f"rho {hm.RHO:g}, K {hm.K_BULK:g} Pa, nu {hm.POISSON:g}, alpha {ALPHA:g} 1/K",
              "load": f"T - T_ref = {DT_HEAT:g} K, p = {P_EXACT:.6g} Pa; v = v0 + G X, G = {G.tolist()} 1/s",
              "steps": f"{N_STEPS}",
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
    bcs = [("AllSurface", "xyz", list(V0), [-1.0, -1.0, -1.0], [1.0, 1.0, 1.0], G.flatten().tolist())]
    hm.box_input(path, run_dir, lower=lo, upper=up, h=h, rho=hm.RHO, model=hm.elastic_model(ALPHA, T_REF),
                 bcs=bcs, initial_velocity=list(V0), initial_velocity_gradient=G.flatten().tolist(), initial_temperature=T_REF + DT_HEAT, final_time=1.0,
                 max_steps=N_STEPS, comment="case b_patch_test",
                 mechanics_extra={"Correction Tolerance": CG_TOL})


def evaluate(run_dir, h):
    hm.check_ranks(run_dir)
    th = hm.history(run_dir)
    if int(th["step"][-1]) != N_STEPS:
        raise RuntimeError(f"the run took {int(th['step'][-1])} steps, {N_STEPS} were asked for")
    mp = read_material_points(run_dir, -1, fields=["stress"])
    t = float(mp["time"])
    s = mp["stress"].reshape(-1, 9)
    s_exact = exact_stress(t).flatten()
    err_s = float(np.max(np.abs(s - s_exact))) / float(np.max(np.abs(s_exact)))
    nd = read_nodes(run_dir, -1, fields=["velocity"])
    v = nd["velocity"].reshape(-1, 3)
    # reference positions from the current ones: x = X + t (v0 + G X)
    X = np.linalg.solve(np.eye(3) + t * G, (nd["position"].reshape(-1, 3) - t * np.array(V0)).T).T
    v_exact = np.array(V0) + X @ G.T
    v_scale = abs(P_EXACT) / (hm.RHO * hm.C_LONG)
    err_v = float(np.max(np.abs(v - v_exact))) / v_scale
    return [dict(quantity="mean_stress", value=float(np.mean(s[:, 8])), reference=float(s_exact[8]), rel_error=err_s,
                 tolerance=1e-6, min_order=None, asserted_at="every"),
            dict(quantity="node_velocity", value=float(np.mean(v[:, 2])), reference=float(np.mean(v_exact[:, 2])),
                 rel_error=err_v, tolerance=1e-6, min_order=None, asserted_at="every")]
