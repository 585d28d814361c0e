"""Case e (one-phase Stefan melting through the apparent heat capacity), shared by the St = 0.1 and St = 1 cases."""

import math

import numpy as np

import hotm_analytic as A
from hotm_inputs import refinement_series
from hotm_column import column_input, material_xml, top_dirichlet_xml

K, RHO, C = 20.0, 8000.0, 500.0          # W/(m K), kg/m^3, J/(kg K): alpha = 5e-6 m^2/s, same in both phases
ALPHA = K / (RHO * C)
LATENT = 2.5e5                           # J/kg (L / c = 500 K)
TM = 1000.0                              # K
H_COARSE = 10.0e-6
SIGMA_COARSE = 0.02                      # smoothing width sigma_T / (Tw - Tm) at H_COARSE, proportional to h
STEPS_COARSE = 100
SUBCOOLING = 3.0                         # initial temperature Tm - 3 sigma_T: f_l = 0.13%, shrinks with sigma_T
SETUPS = {0.1: dict(t_end=10.0e-3, depth=200.0e-6), 1.0: dict(t_end=2.0e-3, depth=250.0e-6)}
INTEGRATOR = "Backward Euler"           # exact energy bookkeeping: BDF2 is not better on the non-smooth enthalpy
FIT_FROM = 0.2                           # the front is fitted over t in [0.2, 1] t_end


def wall_rise(st):
    return st * LATENT / C


def sigma(st, h):
    return SIGMA_COARSE * wall_rise(st) * h / H_COARSE


def texts(st):
    s = SETUPS[st]
    lam = A.neumann_lambda(st)
    d = f"""\
A column [0, 4h]^2 x [-{s['depth'] * 1e6:g} um, 0] of a material with latent heat L = {LATENT:g} J/kg at Tm = {TM:g} K
(c = {C:g} J/(kg K) and k = {K:g} W/(m K) in both phases) starts at Tm - {SUBCOOLING:g} sigma_T; from t = 0 its top face is held at
Tw = Tm + St L / c = {TM + wall_rise(st):g} K (St = {st:g}; "Prescribed Temperature"), the other faces are adiabatic.
The latent heat enters through the apparent heat capacity with an erf-smoothed liquid fraction of width sigma_T
(eqs. 42-44), sigma_T = {SIGMA_COARSE:g} (Tw - Tm) at h = {H_COARSE * 1e6:g} um and proportional to h, so that the model converges to
the sharp one-phase Neumann problem as h -> 0: s(t) = 2 lambda sqrt(alpha t), lambda e^(lambda^2) erf(lambda) = St / sqrt(pi),
lambda = {lam:.6f}. The melt front (the melted volume over the cross-section, from the nodal enthalpies) is tracked at
every step and lambda is fitted by least squares to s = 2 lambda sqrt(alpha t) over t in [{FIT_FROM:g}, 1] x {s['t_end'] * 1e3:g} ms
(the lumped nodal enthalpy melts node by node, so s(t) has an O(h) staircase that the fit averages)."""
    p = {"k, rho, c, L, Tm": f"{K:g} W/(m K), {RHO:g} kg/m^3, {C:g} J/(kg K), {LATENT:g} J/kg, {TM:g} K",
         "Stefan number": f"{st:g} (Tw - Tm = {wall_rise(st):g} K)",
         "smoothing width": f"sigma_T = {SIGMA_COARSE:g} (Tw - Tm) h / {H_COARSE * 1e6:g} um",
         "initial temperature": f"Tm - {SUBCOOLING:g} sigma_T",
         "time": f"{s['t_end'] * 1e3:g} ms, {INTEGRATOR}, steps = round({STEPS_COARSE} {H_COARSE * 1e6:g} um / h)"}
    return d, p


def resolutions(level):
    return refinement_series(H_COARSE, level)


def write_input(st, h, run_dir, path):
    s = SETUPS[st]
    sg = sigma(st, h)
    depths = [0.25 * s["depth"], 0.5 * s["depth"]]  # probes for a look in the plots only: the front comes from the nodes
    column_input(path, h=h, width=4.0 * h, depth=s["depth"], integrator=INTEGRATOR, fields_interval_steps=1,
                 material=material_xml(RHO, C, K, latent=LATENT, tm=TM, sigma=sg),
                 loads=top_dirichlet_xml(TM + wall_rise(st), h), T0=TM - SUBCOOLING * sg, final_time=s["t_end"],
                 steps=int(round(STEPS_COARSE * H_COARSE / h)), run_dir=run_dir, probe_depths=depths,
                 probe_interval_steps=1000000,
                 newton_iterations=50)


def melted_depth(run_dir, h, st):
    """(times, s) with s = the melted volume over the cross-section: sum_a m_a f_l(T_a) / (rho W^2), the lumped
    nodal masses and the nodal liquid fractions of the enthalpy the solver conserves."""
    from hotm_results import read_nodes, snapshots
    sg = sigma(st, h)
    w = 4.0 * h
    times, front = [], []
    for idx, _, t in snapshots(run_dir):
        n = read_nodes(run_dir, idx, fields=["temperature", "mass"])
        fl = 0.5 * (1.0 + np.vectorize(math.erf)((n["temperature"] - TM) / (math.sqrt(2.0) * sg)))
        times.append(t)
        front.append(float(np.sum(n["mass"] * fl)) / (RHO * w * w))
    front = np.array(front)
    return np.array(times), front - front[0]  # the liquid fraction of the initial state (f_l(Tm - 3 sigma)) is not melt


def evaluate(st, run_dir, h):
    s = SETUPS[st]
    times, front = melted_depth(run_dir, h, st)
    use = (times >= FIT_FROM * s["t_end"] * (1 - 1e-9)) & np.isfinite(front)
    if use.sum() < 10:
        raise RuntimeError(f"only {int(use.sum())} front positions in the fit window")
    rt = np.sqrt(times[use])
    lam_fit = float(np.sum(front[use] * rt) / (2.0 * math.sqrt(ALPHA) * np.sum(rt * rt)))
    lam = A.neumann_lambda(st)  # the sharp one-phase limit: smoothing and subcooling both vanish as h -> 0
    tt = np.linspace(0.0, s["t_end"], 200)
    profile = dict(x=times * 1e3, y=front * 1e6, x_ref=tt * 1e3, y_ref=2 * lam * np.sqrt(ALPHA * tt) * 1e6,
                   xlabel="time (ms)", ylabel="melt front depth (um)", title=f"melt front, St = {st:g}",
                   label="HOTM (melted volume / cross-section)", label_ref="Neumann, one-phase, sharp interface")
    return [dict(quantity="lambda", value=lam_fit, reference=lam, tolerance=0.01, min_order=0.5, profile=profile)]

JUSTIFICATION = """\
Tolerance 1% at the finest CI resolution h = 5 um, where sigma_T = 0.01 (Tw - Tm). The model converges to the
sharp one-phase problem as h and sigma_T shrink together; the smoothing (and the subcooling of 3 sigma_T that
keeps the initial state out of the transition) is a first-order perturbation in sigma_T, so first order is the
expectation. Measured (CI, 10 / 7.1 / 5 um, with the variationally consistent correction, the default;
2026-12-22): St = 0.1: +1.29%, +1.06%, +0.83% (order 0.63); St = 1: -0.96%, -0.39%, -0.11% (order 3.1). Before the integration correction: St = 0.1:
+1.14%, +0.96%, +0.73% (order about 0.65); St = 1: +1.04%, +0.53%, +0.19% (order about 2). Asserted: 1% at 5 um
and a least-squares order >= 0.5 (the issue asks that the front converge as the smoothing shrinks; the St = 0.1
case converges more slowly than first order over this range, which is reported as measured). The front is the
melted volume per cross-section (sum_a m_a f_l(T_a) / (rho W^2),
the lumped nodal enthalpy's own liquid fraction, less the initial f_l(Tm - 3 sigma_T)); the crossing of Tm by the
LME field along the axis lags it by about h / 2 (it gave errors of 4-9% before). Backward Euler (exact energy
bookkeeping): BDF2 gave the same lambda to 0.1% but a 4% energy-bookkeeping gap across the latent-heat peak."""
