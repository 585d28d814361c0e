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
BIN = 0.5                                # depth bins of the isotherm front, in h
MOLTEN_VOLUME_ST = (1.0,)                # cases with a Melt Pool list: molten_volume_m3 (time_history.csv) asserted
ROUNDOFF = 1e-9                          # molten_volume_m3 against the same nodal sum from fields.h5
MIN_ORDER = 0.8                          # first order in sigma_T (proportional to h) less a margin of 0.2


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
lambda = {lam:.6f}. The melt front s(t) is the Tm isotherm of the LME temperature field at the material points:
their temperatures are averaged in depth bins of {BIN:g} h across the column, and s is where the bin means cross Tm
(linear interpolation between the two bins around it). It is tracked at every step and lambda is fitted by
least squares to s = 2 lambda sqrt(alpha t) over t in [{FIT_FROM:g}, 1] x {s['t_end'] * 1e3:g} ms.

- `lambda` (asserted): the isotherm front's lambda.
- `lambda_melted_volume` (informational): the same fit to the melted volume per cross-section
  (sum_a m_a f_l(T_a) / (rho W^2), nodal enthalpies), the front this case used before; its errors change sign
  between resolutions for St = 1, so its order is not a convergence order."""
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
                 newton_iterations=50, melt_pool=st in MOLTEN_VOLUME_ST)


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


def isotherm_depth(run_dir, h):
    """(times, s): the depth where the LME field at the material points crosses Tm, from their means in depth
    bins of BIN h (linear interpolation between the deepest bin at or above Tm and the next one)."""
    from hotm_results import read_material_points, snapshots
    times, front = [], []
    for idx, _, t in snapshots(run_dir):
        mp = read_material_points(run_dir, idx, fields=["temperature"])
        depth, T = -mp["position"][:, 2], mp["temperature"]
        k = np.floor(depth / (BIN * h)).astype(int)
        cnt = np.bincount(k)
        ok = cnt > 0
        d = np.bincount(k, depth)[ok] / cnt[ok]
        tb = np.bincount(k, T)[ok] / cnt[ok]
        hot = np.nonzero(tb >= TM)[0]
        times.append(t)
        if hot.size == 0:
            front.append(0.0)
        elif hot[-1] + 1 >= d.size:
            raise RuntimeError(f"the melt front left the column at t = {t} s")
        else:
            i = hot[-1]
            front.append(d[i] + (tb[i] - TM) / (tb[i] - tb[i + 1]) * (d[i + 1] - d[i]))
    return np.array(times), np.array(front)


def molten_volume_depth(run_dir, h):
    """(times, s) with s = (molten_volume_m3 - its initial value) / W^2 from time_history.csv: HOTM's own molten
    volume, the lumped liquid volume sum_p V_p sum_a N_a(x_p) f_l(T_a) (docs/analysis.md)."""
    from hotm_results import read_time_history
    th = read_time_history(run_dir)
    t, v = np.asarray(th["time_s"]), np.asarray(th["molten_volume_m3"])
    if t[0] != 0.0:
        raise RuntimeError(f"time_history.csv starts at t = {t[0]} s, not at the initial state")
    w = 4.0 * h
    return t, (v - v[0]) / (w * w)


def _fit_lambda(st, times, front):
    use = (times >= FIT_FROM * SETUPS[st]["t_end"] * (1 - 1e-9)) & np.isfinite(front)
    if use.sum() < 10:
        raise RuntimeError(f"only {int(use.sum())} front positions in the fit window")
    rt = np.sqrt(times[use])
    return float(np.sum(front[use] * rt) / (2.0 * math.sqrt(ALPHA) * np.sum(rt * rt)))


def first_order_bound(st, h):
    """A priori size (relative to lambda) of the two O(sigma_T) perturbations of the sharp problem at h:
    the smoothing spreads the front over sigma_T / |dT/dz| at the front, which relative to s is
    sigma_T St / (2 lambda^2 (Tw - Tm)) in the Neumann solution; the subcooling of 3 sigma_T adds the sensible heat
    3 c sigma_T to the latent heat the front absorbs, i.e. St -> c (Tw - Tm) / (L + 3 c sigma_T)."""
    lam = A.neumann_lambda(st)
    sg = sigma(st, h)
    smoothing = sg * st / (2.0 * lam * lam * wall_rise(st))
    subcooling = abs(A.neumann_lambda(C * wall_rise(st) / (LATENT + SUBCOOLING * C * sg)) - lam) / lam
    return smoothing, subcooling


def evaluate(st, run_dir, h):
    s = SETUPS[st]
    lam = A.neumann_lambda(st)  # the sharp one-phase limit: smoothing and subcooling both vanish as h -> 0
    times, front = isotherm_depth(run_dir, h)
    lam_iso = _fit_lambda(st, times, front)
    tv, vol = melted_depth(run_dir, h, st)
    lam_vol = _fit_lambda(st, tv, vol)
    tt = np.linspace(0.0, s["t_end"], 200)
    profile = dict(x=times * 1e3, y=front * 1e6, x_ref=tt * 1e3, y_ref=2 * lam * np.sqrt(ALPHA * tt) * 1e6,
                   xlabel="time (ms)", ylabel="melt front depth (um)", title=f"melt front, St = {st:g}",
                   label="HOTM (Tm isotherm of the material points)", label_ref="Neumann, one-phase, sharp interface")
    tol = sum(first_order_bound(st, h))
    rows = [dict(quantity="lambda", value=lam_iso, reference=lam, tolerance=tol, min_order=MIN_ORDER,
                 profile=profile),
            dict(quantity="lambda_melted_volume", value=lam_vol, reference=lam, tolerance=None, min_order=None)]
    if st in MOLTEN_VOLUME_ST:
        tm, vm = molten_volume_depth(run_dir, h)
        # The same sum as melted_depth's, in another order (points, not nodes): equal to round-off at every step.
        idx = np.searchsorted(tv, tm - 1e-9 * s["t_end"])
        if len(tv) != len(tm) or np.any(np.abs(tv[np.minimum(idx, len(tv) - 1)] - tm) > 1e-9 * s["t_end"]):
            raise RuntimeError("time_history.csv has steps without a fields.h5 snapshot")
        gap = float(np.max(np.abs(vm - vol[idx]))) / float(np.max(np.abs(vol)))
        # Its two O(sigma_T) perturbations nearly cancel (subcooling low, the mushy zone's liquid ahead of T_m high):
        # the error changes sign between 5 and 3.5 um, so convergence is asserted as the first-order envelope of
        # first_order_bound at every resolution, not as an order (JUSTIFICATION).
        rows += [dict(quantity="lambda_molten_volume", value=_fit_lambda(st, tm, vm), reference=lam, tolerance=tol,
                      asserted_at="every", min_order=None),
                 # As the ratio 1 + gap: the rank-agreement row compares values, and two round-offs need not agree.
                 dict(quantity="molten_volume_vs_nodal_sum", value=1.0 + gap, reference=1.0, rel_error=gap,
                      tolerance=ROUNDOFF, asserted_at="every", min_order=None)]
    return rows

JUSTIFICATION = f"""\
The model converges to the sharp one-phase problem as h and sigma_T (proportional to h) shrink together; it is
perturbed at first order in sigma_T in two ways, whose size is known before any run (`first_order_bound`):
the smoothing spreads the front over sigma_T / |dT/dz|, which relative to s is sigma_T St / (2 lambda^2 (Tw - Tm))
in the Neumann solution (1.03% for St = 0.1, 1.30% for St = 1 at h = 5 um), and the initial subcooling of
3 sigma_T adds the sensible heat 3 c sigma_T to the latent heat the front absorbs, St -> c (Tw - Tm) / (L + 3 c sigma_T)
(0.14% and 1.16% of lambda at 5 um). Asserted: |lambda - lambda_exact| / lambda_exact <= the sum of the two at
the finest CI resolution (1.18% for St = 0.1, 2.46% for St = 1), and a least-squares order >= {MIN_ORDER:g}: first order
less 0.2: over the factor 2 in h of the CI level, e = C1 h + C2 h^2 has a slope (coarsest to finest) of
1 + log2((1 + r) / (1 + r / 2)), r = C2 h / C1 at the coarsest h, so 0.8 allows a second-order term of the
opposite sign up to r = -0.23. The signed errors must keep one sign (the driver fails an order through zero).
The front is the Tm isotherm of the material-point field, averaged across the column in depth bins of {BIN:g} h
(interpolating across the kink of the profile at the front is itself an O(h) error, consistent with the
expected order). Measured on 1 rank (CI, 10 / 7.1 / 5 um): St = 0.1: +1.25%, +0.87%, +0.59% (pairwise orders 1.04, 1.14);
St = 1: -1.74%, -1.26%, -0.88% (0.92, 1.04); the St = 1 errors are about 0.75 of the subcooling estimate, with its sign.
The melted-volume front used before (`lambda_melted_volume`, informational) measured St = 0.1: +1.28%, +1.06%,
+0.83% (order 0.63) and St = 1: -0.96%, -0.41%, -0.11%, heading through zero: two O(h) terms of opposite sign
cancelling, not convergence, so it is no longer asserted. Backward Euler (exact energy bookkeeping): BDF2 gave
the same lambda to 0.1% but a 4% energy-bookkeeping gap across the latent-heat peak.

**HOTM's `molten_volume_m3` (St = 1, which has a `Melt Pool` list).** It is the lumped liquid volume sum_p V_p
sum_a N_a(x_p) f_l(T_a) (docs/analysis.md), the same quantity as the melted-volume front above summed over the
points instead of the nodes. Asserted: (1) `molten_volume_vs_nodal_sum` (reported as 1 + that), the largest
difference over the steps between (molten_volume_m3 - its initial value) / W^2 and that nodal sum from fields.h5,
relative to the latter's largest value, <= {ROUNDOFF:g} at every resolution: the two are equal in exact arithmetic
(m_a = sum_p N_a(x_p) m_p, V_p = m_p / rho), so only round-off separates them. (2) `lambda_molten_volume`, lambda
fitted to it as to the front, within the same a priori first-order bound as `lambda` (smoothing plus subcooling,
proportional to h) at every resolution: the liquid content of the smoothed model differs from the sharp front by
the same two O(sigma_T) perturbations, the mushy zone's spread (bounded by the spread sigma_T / |dT/dz|) and the
subcooling's sensible heat, so an envelope C h with C from theory is what convergence means here. No order is
asserted: the two perturbations have opposite signs (the subcooling slows the front; the smoothing's liquid ahead
of T_m, where the solid warms slowly towards it, adds volume) and nearly cancel, so the error passes through zero.
Measured on 1 rank, 2026-12-22, at h = 10, 7.1, 5, 3.5, 2.5 um (the last two: the long level): -0.96%, -0.39%,
-0.11%, +0.032%, +0.086% (bounds 4.9%, 3.5%, 2.5%, 1.7%, 1.2%). Whether the limit is exactly zero these meshes do
not settle: a fit e0 + a h + b h^2 gives e0 = +0.15%, one through zero (a h + b h^2) leaves residuals up to
0.036%; the envelope would catch an offset of 0.15% only below h = 0.3 um. On 2 ranks (CI) the same errors (1.9e-13
from 1 rank's), the gap to the nodal sum 2e-15 to 4e-15 on both. The cell mean of f_l(T) that `molten_volume_m3`
was before stayed 0.70%, 0.74%, 0.71% high at the CI resolutions (docs/analysis.md)."""
