"""Case f: OTM seizing contact (docs/contact.md): a hot and a cold block colliding head-on, and two molten drops
coalescing, in one run (the pairs 500 um apart never interact)."""

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import droplet_common as dc  # noqa: E402
import hotm_results as hr  # noqa: E402

NAME = "f_contact"
RANK_AGREEMENT_TOLERANCE = 1e-5  # derived in JUSTIFICATION
L, GAP, V0 = 1.0e-4, 3.0e-5, 2.0         # block edge (m), gap between the blocks (m), A's speed (m/s)
T_HOT, T_COLD = 400.0, 300.0             # K
RHO_S, C_S, K_S = 4000.0, 500.0, 2.0e4   # solid: kg/m^3, J/(kg K), W/(m K) (high k: equilibrium within the run)
BULK_S, NU_S = 1.0e7, 0.25               # solid: Pa, -
R, BULK_L, MU = 1.0e-4, 1.0e7, 0.1       # drops: radius (m), bulk modulus (Pa), viscosity (Pa s)
Y_DROPS = 6.0e-4                         # the drops' centres' y (m): far from the blocks
V_DROP = 0.5                             # each drop's speed towards the other (m/s)
H_BLOCK = 4.0e-5                         # the blocks' element size (m)
T_END = {"ci": 2.5e-5, "long": 5.0e-4}
ASPECT_TOLERANCE = 0.1  # one drop: the inertia ellipsoid within 10% of a sphere (JUSTIFICATION)
_LEVEL = ["ci"]  # set by resolutions(): the driver asks for them before writing the inputs
T_EQ = 0.5 * (T_HOT + T_COLD)
ALPHA = K_S / (RHO_S * C_S)
TAU = 4.0 * L * L / (math.pi ** 2 * ALPHA)  # slowest mode of the two joined blocks (s)
R_EQ = 2.0 ** (1.0 / 3.0) * R
D_INF = 0.75 * R_EQ  # two hemispheres' centroids in the coalesced sphere (s = 3 R/8 each)

DESCRIPTION = f"""\
Two pairs of bodies in one run, 500 um apart (the drops at the long level only: they cost three quarters of
the run).

**Blocks.** Two {L * 1e6:g} um cubes of an elastic solid (rho {RHO_S:g} kg/m^3, K {BULK_S:g} Pa, nu {NU_S:g}; c {C_S:g}
J/(kg K), k {K_S:g} W/(m K)), {GAP * 1e6:g} um apart along x (less than a support radius, about 2.8 h = 110 um: the
old welded search shared nodes across this gap from step 0). A at {T_HOT:g} K moves at {V0:g} m/s onto B at
{T_COLD:g} K, at rest. Momentum Relumping on (eq. 29), no artificial viscosity.
- `momentum_x`: the blocks' x momentum sum_a m_a v_a (their nodes) at the end over the initial one.
- `separation_speed`: |v_B - v_A| / v0 at the end, v the mass-weighted nodal velocity of each block, mean of the
  last 5 snapshots: 0 if they stick, about 1 if they bounce.
- `insulated_before_contact`: the mean temperature of A at the last snapshot where the meshes are still more than
  0.5 h_max apart (no seizing is possible then); CI level only (the long level's snapshots, every 16.7 us, start
  after the blocks meet at 5 us).
- `solid_energy`: sum_p m_p c T_p over the blocks' points at the end over the start (with a constant c this is the
  lumped nodal enthalpy of the blocks' nodes exactly).
- `equilibrium_T_hot`, `equilibrium_T_cold`: each block's mean temperature at the end against the energy balance's
  (T_hot + T_cold) / 2.

**Drops.** Two liquid balls of radius {R * 1e6:g} um (rho {dc.RHO:g} kg/m^3, sigma {dc.SIGMA:g} N/m, K {BULK_L:g} Pa,
mu {MU:g} Pa s), 0.1 h apart, each moving at {V_DROP:g} m/s towards the other.
- `drop_volume`: the drops' volume at the end over the summed initial volume.
- `coalescence_progress`: (d_0 - d) / (d_0 - d_inf), d the distance of the two drops' centroids, d_inf = 0.75 R_eq
  that of the two halves of the coalesced sphere of radius R_eq = 2^(1/3) R (by symmetry the mid-plane keeps
  the two drops' material apart): 0 at the start, 1 when fully coalesced. Reported.
- `coalescence_aspect`: the shape of the two drops together at the end, sqrt(I_max / I_min) of the principal
  second moments of their points' mass about the joint centroid: 1 for one sphere, 2.45 for two touching
  spheres (2.54 at the start with the gap and the mesh), against 1."""

PARAMETERS = {"blocks": f"{L * 1e6:g} um, gap {GAP * 1e6:g} um, h {H_BLOCK * 1e6:g} um, v0 {V0:g} m/s",
              "drops": f"R {R * 1e6:g} um, h 33.3 um, mu {MU:g} Pa s, K {BULK_L:g} Pa",
              "final time": f"CI {T_END['ci'] * 1e6:g} us (blocks), long {T_END['long'] * 1e6:g} us (blocks and drops)",
              "Contact": "Seizing, Contact Distance 0.5 h"}

JUSTIFICATION = f"""\
- `momentum_x` (1e-12, every resolution; the blocks only: the surface tension on the drops is an external
  force whose discrete sum is not zero once part of the surface is in contact): the internal forces sum to zero at every point (sum_a grad N_a = 0,
  kept by the corrected gradients) and the re-lumping (eq. 29) sums to the points' momentum by the partition of
  unity, which is the nodes' momentum before the step (eq. 27 from the old shape functions): round-off only,
  about 1e-16 per step and node sum, some 1e3 steps -> 1e-13; 1e-12 leaves a factor 10.
- `separation_speed` (0.05): a bounce separates the blocks at about the impact speed (value near 1); seized
  supports glue them, and the pair then vibrates elastically about the common velocity (the waves cross a
  block in L/c = 1.5 us): the nodal mean velocities of the two blocks differ by the vibration's amplitude, a few
  per cent of v0 after the inelastic re-lumping (0.5% measured at one snapshot in development).
- `insulated_before_contact` (1e-12): before seizing no support holds a node of the other block, so the thermal
  operator has no entry between them and A's temperature stays exactly uniform (round-off of the solve only).
- `solid_energy` (2e-6): Backward Euler conserves energy exactly up to the Newton residual (Newton Tolerance 1e-8
  of the initial residual, which is at most the heat moved in a thermal step, m c dT <= 2e-4 J): 2e-12 J per
  step, 1e-10 J over 25 thermal steps (CI; 4e-10 J over 400, long) against the blocks' 1.4e-3 J: 1e-7 (3e-7);
  2e-6 leaves a factor of 7 or more. No mechanical dissipation: elastic, no artificial viscosity, no thermal
  expansion; the reconnections carry the temperatures conservatively (thermal/Hotm_EnthalpyTransfer).
- `equilibrium_T_*` (1e-3): that heat crossed the contact. Without exchange each block stays 50 K (0.14
  relative) from 350 K; with it the difference decays, but not with the bulk's slowest mode (tau = 4 L^2 /
  (pi^2 alpha) = {TAU * 1e6:.2f} us, 40 tau in the 18 us after contact): the bridged gap conducts less than the
  bulk, and its conductance has no analytic value, so no decay rate is claimed. Measured at the CI level: 1.2e-5
  (0.004 K) on 1 and 2 ranks, a decay by about 0.6 per 1 us thermal step after contact. 1e-3 is 140 times below
  the no-exchange value.
- Rank agreement (1e-5 for this case): seizing is a threshold decision (the sign of eq. 28, the contact
  distance); sums in another order on two ranks (1e-16) can move a seizure by one step, which changes the state
  by a share of one step's motion. Measured: blocks alone (CI) 2.6e-8 (separation speed), 4e-11 (the
  temperature field); with the drops in the same run (25 us, another partition) 2.3e-6 (the blocks' separation
  speed), 2.5e-8 (momentum), 1.2e-9 (volume). 1e-5 leaves a factor 4 over the worst (not derived from first
  principles).
- `drop_volume` (0.01, the issue's): the drops are weakly compressible; the Laplace pressure 2 sigma / R = {2 * dc.SIGMA / R:.0f}
  Pa compresses them by p / K = {2 * dc.SIGMA / R / BULK_L:.1e}; the rest is the volume error of the OTM update.
- `coalescence_aspect` (0.1, long level): "coalesced into one drop" is defined as the inertia ellipsoid within
  10% of a sphere: an l = 2 deformation of about 7% amplitude of one drop, against 1.45 for two touching
  spheres (the aspect minus 1). It is not a rate: the drops are driven by the Laplace pressure over their facing
  caps (no surface tension where the other body's supports reach, docs/contact.md) and the motion is damped by
  the viscosity and the momentum re-lumping, so the time to coalesce has no analytic value; the end time (500 us,
  about 10 capillary times sqrt(rho R^3 / sigma) = 54 us) was chosen from the development runs (aspect 1.13 at
  400 us, 1.02 at 500 us), which is why the 10% criterion, not the measured value, sets the tolerance.
- `coalescence_progress`: reported (it overshoots 1 slightly as the joined drop oscillates)."""


def resolutions(level):
    # One mesh: the case checks conservation and contact, not convergence; the long level runs longer.
    _LEVEL[0] = level
    return [1.0e-4 / 3.0]


def write_input(h, run_dir, path):
    p = dc.p
    t_end = T_END[_LEVEL[0]]
    h_drop = 1.0e-4 / 3.0
    gap_drop = 0.1 * h_drop

    def box(name, lo, hi):
        return (f'<ParameterList name="{name}">{p("Type", "string", "Box")}{p("Lower Corner", "Array(double)", lo)}'
                f'{p("Upper Corner", "Array(double)", hi)}{p("Element Size", "double", H_BLOCK)}</ParameterList>')

    def ball(name, cx):
        return (f'<ParameterList name="{name}">{p("Type", "string", "Sphere")}{p("Radius", "double", R)}'
                f'{p("Element Size", "double", h_drop)}{p("Center", "Array(double)", [cx, Y_DROPS, 0.0])}</ParameterList>')

    def region(name, mat, model, T, v):
        return (f'<ParameterList name="{name}">{p("Material", "string", mat)}{p("Stress Model", "string", model)}'
                f'{p("Initial Temperature", "double", T)}{p("Initial Velocity", "Array(double)", [v, 0.0, 0.0])}</ParameterList>')

    cx = R + 0.5 * gap_drop
    drops = _LEVEL[0] == "long"  # the drops cost three quarters of the run: long only
    drops_geo = f'{ball("DropL", -cx)}{ball("DropR", cx)}' if drops else ""
    drops_reg = (f'{region("DropL", "Liquid", "Liquid", 2000.0, V_DROP)}{region("DropR", "Liquid", "Liquid", 2000.0, -V_DROP)}'
                 if drops else "")
    tractions = (f'<ParameterList name="Tractions"><ParameterList name="Surface Tension">{p("Type", "string", "Surface Tension")}'
                 f'{p("Surface Tension", "double", dc.SIGMA)}{p("Curvature Neighbourhood", "double", 2 * h_drop)}'
                 '</ParameterList></ParameterList>' if drops else "")
    xml = f"""<!-- case f_contact (written by verification/droplet/f_contact/case.py) -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">{box("A", [0.0, 0.0, 0.0], [L, L, L])}{box("B", [L + GAP, 0.0, 0.0], [2 * L + GAP, L, L])}
    {drops_geo}</ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="Solid">{p("Type", "string", "Constant Properties")}{p("Density", "double", RHO_S)}{p("Specific Heat", "double", C_S)}{p("Thermal Conductivity", "double", K_S)}</ParameterList>
    <ParameterList name="Liquid">{p("Type", "string", "Constant Properties")}{p("Density", "double", dc.RHO)}{p("Specific Heat", "double", 700.0)}{p("Thermal Conductivity", "double", 30.0)}{p("Melting Temperature", "double", 1900.0)}</ParameterList>
  </ParameterList>
  <ParameterList name="Stress Models">
    <ParameterList name="Elastic">{p("Type", "string", "Thermo Elastic")}{p("Bulk Modulus", "double", BULK_S)}{p("Poisson's Ratio", "double", NU_S)}{p("Thermal Expansion Coefficient", "double", 0.0)}{p("Reference Temperature", "double", 300.0)}</ParameterList>
    <ParameterList name="Liquid">{p("Type", "string", "Newtonian Liquid")}{p("Bulk Modulus", "double", BULK_L)}{p("Viscosity", "double", MU)}</ParameterList>
  </ParameterList>
  <ParameterList name="Regions">{region("A", "Solid", "Elastic", T_HOT, V0)}{region("B", "Solid", "Elastic", T_COLD, 0.0)}
    {drops_reg}</ParameterList>
  <ParameterList name="Mechanics">{p("Artificial Viscosity", "bool", False)}{p("Momentum Relumping", "bool", True)}</ParameterList>
  {tractions}
  <ParameterList name="Thermal Solver"/>
  <ParameterList name="Time">{p("Final Time", "double", t_end)}{p("Time Step", "double", 1.0e-6)}</ParameterList>
  <ParameterList name="Output">{p("Run Directory", "string", run_dir)}{p("Time History Interval", "int", 20)}
    <ParameterList name="fields">{p("Type", "string", "XDMF")}{p("Time Interval", "double", t_end / 30)}</ParameterList>
  </ParameterList>
</ParameterList>
"""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        f.write(xml)


def _bodies(run_dir, i):
    """Per body (0 A, 1 B, 2 DropL, 3 DropR, in the order of the Geometry list): points and nodes of snapshot i."""
    m = hr.read_material_points(run_dir, i, fields=["temperature", "body_id", "mass", "volume", "spacing"])
    n = hr.read_nodes(run_dir, i, fields=["velocity", "body_id", "mass"])
    return m, n


def _body_ids(m):
    """Body ids of the blocks and the drops from the point positions (the mesher numbers bodies its own way)."""
    x = np.asarray(m["position"], float)
    b = np.asarray(m["body_id"], float).reshape(-1).astype(int)
    ids = {}
    for k in np.unique(b):
        c = x[b == k].mean(axis=0)
        if c[1] > 0.5 * Y_DROPS:
            ids["DropL" if c[0] < 0 else "DropR"] = k
        else:
            ids["A" if c[0] < L + 0.5 * GAP else "B"] = k
    if sorted(ids) not in (["A", "B"], ["A", "B", "DropL", "DropR"]):
        raise RuntimeError(f"could not tell the four bodies apart: {ids}")
    return ids


def evaluate(run_dir, h):
    __import__("hotm_mechanics").check_ranks(run_dir)
    ns = len(hr.snapshots(run_dir))
    m0, _ = _bodies(run_dir, 0)
    ids = _body_ids(m0)
    cs = C_S
    ts, TA, TB, E, gap, vrel, dist, vol, hmax, px, aspect = [], [], [], [], [], [], [], [], [], [], []
    for i in range(ns):
        m, n = _bodies(run_dir, i)
        bp = np.asarray(m["body_id"], float).reshape(-1).astype(int)
        bn = np.asarray(n["body_id"], float).reshape(-1).astype(int)
        T = np.asarray(m["temperature"], float).reshape(-1)
        w = np.asarray(m["mass"], float).reshape(-1)
        V = np.asarray(m["volume"], float).reshape(-1)
        xp = np.asarray(m["position"], float)
        xn = np.asarray(n["position"], float)
        vn = np.asarray(n["velocity"], float).reshape(-1, 3)
        mn = np.asarray(n["mass"], float).reshape(-1)
        a, b = bp == ids["A"], bp == ids["B"]
        hmax.append(float(np.asarray(m["spacing"], float).reshape(-1)[a | b].max()))
        ts.append(m["time"])
        TA.append((w[a] * T[a]).sum() / w[a].sum())
        TB.append((w[b] * T[b]).sum() / w[b].sum())
        E.append(cs * ((w[a] * T[a]).sum() + (w[b] * T[b]).sum()))
        gap.append(xn[bn == ids["B"], 0].min() - xn[bn == ids["A"], 0].max())
        va = (mn[bn == ids["A"]] * vn[bn == ids["A"], 0]).sum() / mn[bn == ids["A"]].sum()
        vb = (mn[bn == ids["B"]] * vn[bn == ids["B"], 0]).sum() / mn[bn == ids["B"]].sum()
        vrel.append(vb - va)
        ab = (bn == ids["A"]) | (bn == ids["B"])
        px.append(float((mn[ab] * vn[ab, 0]).sum()))
        if "DropL" in ids:
            l, r = bp == ids["DropL"], bp == ids["DropR"]
            cl = (w[l, None] * xp[l]).sum(axis=0) / w[l].sum()
            cr = (w[r, None] * xp[r]).sum(axis=0) / w[r].sum()
            dist.append(float(np.linalg.norm(cr - cl)))
            vol.append(V[l].sum() + V[r].sum())
            lr = l | r
            y = xp[lr] - (w[lr, None] * xp[lr]).sum(axis=0) / w[lr].sum()
            ev = np.linalg.eigvalsh(np.einsum("p,pi,pj->ij", w[lr], y, y))
            aspect.append(float(math.sqrt(ev[-1] / ev[0])))
    ts, TA, TB, gap = np.array(ts), np.array(TA), np.array(TB), np.array(gap)
    apart = np.where(gap > 0.5 * np.array(hmax))[0]  # seizing needs two nodes within 0.5 h of a point
    # The long level writes every 16.7 us, after the blocks meet (at 5 us): the insulation is the CI level's row.
    insulation = not dist
    if insulation and (len(apart) < 2 or apart[-1] == ns - 1):
        raise RuntimeError(f"the blocks were never apart and then in contact (gaps {gap})")
    before = TA[apart[-1]] if insulation else None
    sep = abs(float(np.mean(vrel[-5:]))) / V0
    profile = dict(x=ts * 1e6, y=TA, x_ref=ts * 1e6, y_ref=np.full_like(ts, T_EQ), xlabel="t (us)",
                   ylabel="mean temperature of block A (K)", title="hot block meets cold block", label="HOTM",
                   label_ref="(T_hot + T_cold) / 2")
    out = [
        dict(quantity="momentum_x", value=px[-1] / px[0], reference=1.0, tolerance=1e-12, asserted_at="every"),
        dict(quantity="separation_speed", value=sep, reference=0.0, rel_error=sep, signed_error=sep, tolerance=0.05),
        dict(quantity="solid_energy", value=E[-1] / E[0], reference=1.0, tolerance=2e-6, asserted_at="every"),
        dict(quantity="equilibrium_T_hot", value=TA[-1], reference=T_EQ, tolerance=1e-3, profile=profile),
        dict(quantity="equilibrium_T_cold", value=TB[-1], reference=T_EQ, tolerance=1e-3),
    ]
    if insulation:
        out.insert(2, dict(quantity="insulated_before_contact", value=before, reference=T_HOT, tolerance=1e-12,
                           asserted_at="every"))
    if dist:
        progress = (dist[0] - dist[-1]) / (dist[0] - D_INF)
        out += [dict(quantity="drop_volume", value=vol[-1] / vol[0], reference=1.0, tolerance=0.01, asserted_at="every"),
                dict(quantity="coalescence_progress", value=progress, reference=1.0, tolerance=None),
                dict(quantity="coalescence_aspect", value=aspect[-1], reference=1.0, tolerance=ASPECT_TOLERANCE)]
    return out
