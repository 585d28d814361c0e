"""Shared pieces of the mechanics suite (verification/mechanics): the input of a box of one material with a
stress model, velocity boundary conditions, gravity and an initial velocity or temperature; the rank count a
run reports; time-history helpers (zero crossings, log-linear fits).

Every case is an unstructured Gmsh box (tetrahedra of size h). Velocity boundary conditions select surface nodes
by boxes; `faces()` builds the boxes of the six faces with a margin of h/100 so that the edges belong to both
faces they bound.
"""

import math
import os
import re
import shlex

import numpy as np

from hotm_inputs import fmt

__all__ = ["p", "box_input", "face_bc", "check_ranks", "history", "zero_crossings", "loglinear_rate",
           "roller_sides", "requested_ranks", "reported_ranks"]


def p(name, typ, value):
    return f'<Parameter name="{name}" type="{typ}" value="{fmt(value)}"/>'


def face_bc(name, lower, upper, h, face, components, velocity=(0.0, 0.0, 0.0)):
    """A velocity condition on the face '-x', '+x', '-y', '+y', '-z' or '+z' of the box [lower, upper]."""
    axis = "xyz".index(face[1])
    lo = [c - 1.0 for c in lower]
    hi = [c + 1.0 for c in upper]
    eps = 0.01 * h
    if face[0] == "-":
        lo[axis], hi[axis] = lower[axis] - eps, lower[axis] + eps
    else:
        lo[axis], hi[axis] = upper[axis] - eps, upper[axis] + eps
    return (name, components, list(velocity), lo, hi)


def roller_sides(lower, upper, h, axes="xy"):
    """Rollers (the normal velocity 0) on both faces normal to each of the given axes."""
    out = []
    for a in axes:
        out.append(face_bc(f"Roller_{a}_lo", lower, upper, h, "-" + a, a))
        out.append(face_bc(f"Roller_{a}_hi", lower, upper, h, "+" + a, a))
    return out


def box_input(path, run_dir, *, lower, upper, h, rho, model, bcs=(), gravity=(0.0, 0.0, 0.0),
              initial_velocity=(0.0, 0.0, 0.0), initial_velocity_gradient=None, initial_temperature=293.15, final_time, cfl=0.3,
              artificial_viscosity=False, av_c1=None, fields_time_interval=None, fields_step_interval=None,
              history_interval=1, max_steps=None, comment="", mechanics_extra=None):
    """Write the input of one box. model: dict of the stress model's parameters (with "Type"). bcs: tuples (name,
    components, velocity, box lower, box upper[, velocity gradient (9, row by row)])."""
    model_xml = "".join(p(k, "string" if isinstance(v, str) else "double", v) for k, v in model.items())
    bc_xml = "".join(
        f'<ParameterList name="{b[0]}">{p("Components", "string", b[1])}{p("Velocity", "Array(double)", b[2])}'
        f'{p("Box Lower", "Array(double)", b[3])}{p("Box Upper", "Array(double)", b[4])}'
        + (p("Velocity Gradient", "Array(double)", list(b[5])) if len(b) > 5 else "") + '</ParameterList>'
        for b in bcs)
    vgrad = (p("Initial Velocity Gradient", "Array(double)", list(initial_velocity_gradient))
             if initial_velocity_gradient is not None else "")
    bcs_list = f'<ParameterList name="Boundary Conditions">{bc_xml}</ParameterList>' if bcs else ""
    av = p("Artificial Viscosity", "bool", bool(artificial_viscosity))
    if av_c1 is not None:
        av += p("Artificial Viscosity C1", "double", float(av_c1))
    for k, v in (mechanics_extra or {}).items():
        av += p(k, "bool" if isinstance(v, bool) else "double", v)
    writer = ""
    if fields_time_interval is not None:
        writer = p("Time Interval", "double", float(fields_time_interval))
    elif fields_step_interval is not None:
        writer = p("Step Interval", "int", int(fields_step_interval))
    else:
        writer = p("Step Interval", "int", 100000000)  # first and last snapshot only
    steps = p("Maximum Steps", "int", int(max_steps)) if max_steps else ""
    xml = f"""<!-- {comment or 'Mechanics verification box'} (written by verification/lib/hotm_mechanics.py). -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry"><ParameterList name="Body">{p("Type", "string", "Box")}
    {p("Lower Corner", "Array(double)", list(lower))}{p("Upper Corner", "Array(double)", list(upper))}
    {p("Element Size", "double", h)}</ParameterList></ParameterList>
  <ParameterList name="Materials"><ParameterList name="Solid">{p("Type", "string", "Constant Properties")}
    {p("Density", "double", rho)}{p("Specific Heat", "double", 500.0)}{p("Thermal Conductivity", "double", 20.0)}
  </ParameterList></ParameterList>
  <ParameterList name="Stress Models"><ParameterList name="Model">{model_xml}</ParameterList></ParameterList>
  <ParameterList name="Regions"><ParameterList name="Body">{p("Material", "string", "Solid")}
    {p("Stress Model", "string", "Model")}{p("Initial Velocity", "Array(double)", list(initial_velocity))}{vgrad}
    {p("Initial Temperature", "double", initial_temperature)}</ParameterList></ParameterList>
  <ParameterList name="Mechanics">{p("Gravity", "Array(double)", list(gravity))}{p("CFL Safety Factor", "double", cfl)}
    {av}{bcs_list}</ParameterList>
  <ParameterList name="Time">{p("Final Time", "double", final_time)}{p("Time Step", "double", final_time)}{steps}
  </ParameterList>
  <ParameterList name="Output">{p("Run Directory", "string", run_dir)}{p("Time History Interval", "int", history_interval)}
    <ParameterList name="fields">{p("Type", "string", "XDMF")}{writer}</ParameterList>
  </ParameterList>
</ParameterList>
"""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        f.write(xml)
    return path


# ----------------------------------------------------------------------------------------------------------
# rank count: what the run reports against what the driver asked for
# ----------------------------------------------------------------------------------------------------------

def reported_ranks(run_dir):
    """The rank count in run.log ('... on N MPI rank(s)'), or None."""
    with open(os.path.join(run_dir, "run.log")) as f:
        m = re.search(r"on (\d+) MPI rank", f.read(20000))
    return int(m.group(1)) if m else None


def requested_ranks(run_dir):
    """The rank count of the command the driver ran (its work directory's command.txt: '-np N', else 1)."""
    cmd = os.path.join(os.path.dirname(os.path.abspath(run_dir)), "command.txt")
    with open(cmd) as f:
        words = shlex.split(f.read())
    for a, b in zip(words, words[1:]):
        if a in ("-np", "-n", "--np"):
            return int(b)
    return 1


def check_ranks(run_dir):
    """Raises (the case's evaluation then fails) unless run.log reports the rank count that was requested."""
    want, got = requested_ranks(run_dir), reported_ranks(run_dir)
    if got != want:
        raise RuntimeError(f"{run_dir}/run.log reports {got} MPI rank(s), {want} were requested")
    return got


# ----------------------------------------------------------------------------------------------------------
# time histories
# ----------------------------------------------------------------------------------------------------------

def history(run_dir):
    import hotm_results
    return hotm_results.read_time_history(run_dir)


def zero_crossings(t, y, direction=0):
    """Times where y changes sign (linear interpolation); direction +1: upward only, -1: downward only."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    out = []
    for i in range(len(y) - 1):
        a, b = y[i], y[i + 1]
        if a == 0.0 or a * b >= 0.0 and b != 0.0:
            continue
        if direction > 0 and not (a < 0 <= b):
            continue
        if direction < 0 and not (a > 0 >= b):
            continue
        out.append(t[i] + (t[i + 1] - t[i]) * a / (a - b))
    return np.array(out)


def loglinear_rate(t, y, t0, t1):
    """Least-squares slope of log y over t0 <= t <= t1 (1/s) and the number of samples used."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    sel = (t >= t0) & (t <= t1) & (y > 0)
    if sel.sum() < 3:
        raise RuntimeError(f"only {int(sel.sum())} positive samples in [{t0:g}, {t1:g}] s for the log-linear fit")
    return float(np.polyfit(t[sel], np.log(y[sel]), 1)[0]), int(sel.sum())


def mode_momentum_factor():
    """sum over odd n of 8/(n pi)^2 = 1 (a check used by the cases' texts)."""
    return sum(8.0 / (n * math.pi) ** 2 for n in range(1, 20001, 2))


# ----------------------------------------------------------------------------------------------------------
# the suite's elastic material (soft, so that the numbers are of order one; the step count is set by h/L only)
# ----------------------------------------------------------------------------------------------------------

RHO = 1000.0        # kg/m^3
K_BULK = 1.0e7      # Pa
POISSON = 0.25
MU = 3.0 * K_BULK * (1.0 - 2.0 * POISSON) / (2.0 * (1.0 + POISSON))   # 6e6 Pa
M_PWAVE = K_BULK + 4.0 / 3.0 * MU                                       # P-wave (uniaxial strain) modulus
E_YOUNG = 9.0 * K_BULK * MU / (3.0 * K_BULK + MU)                       # 1.5e7 Pa
C_LONG = math.sqrt(M_PWAVE / RHO)                                       # 134.16 m/s


def elastic_model(alpha=None, t_ref=None):
    m = {"Type": "Thermo Elastic", "Bulk Modulus": K_BULK, "Poisson's Ratio": POISSON}
    if alpha is not None:
        m["Thermal Expansion Coefficient"] = alpha
    if t_ref is not None:
        m["Reference Temperature"] = t_ref
    return m


def node_angular_momentum(run_dir, snapshot):
    """sum_a m_a x_a x v_a over the nodes of one snapshot (x at t_n, v at t_n+1/2: the central-difference pair
    whose sum is conserved exactly when the internal forces exert no net torque), and the snapshot's time."""
    import hotm_results
    n = hotm_results.read_nodes(run_dir, snapshot, fields=["mass", "velocity"])
    m = np.asarray(n["mass"], float).reshape(-1)
    return np.sum(m[:, None] * np.cross(n["position"], n["velocity"]), axis=0), n["time"]


def midpoint_kinetic_energy(ke):
    """KE at t_n from the half-step values of time_history.csv (row n holds v_n+1/2): (KE_n-1/2 + KE_n+1/2)/2,
    second order in dt; row 0 keeps its own value."""
    ke = np.asarray(ke, float)
    out = ke.copy()
    out[1:] = 0.5 * (ke[:-1] + ke[1:])
    return out


def time_average_point_field(run_dir, field, component, t_end, writer="fields"):
    """Trapezoidal time average over [0, t_end] of one component of a material-point field, over all snapshots of
    fields.h5 (one file open; entries sorted by global_id). Returns (reference positions (n x 3), average (n),
    number of snapshots). The last snapshot must be at t_end."""
    import h5py
    import hotm_results
    snaps = hotm_results.snapshots(run_dir, writer)
    ts = np.array([s[2] for s in snaps])
    if len(ts) < 2 or abs(ts[-1] - t_end) > 1e-9 * t_end:
        raise RuntimeError(f"{run_dir}: the last of {len(ts)} snapshots is at {ts[-1]:g} s, not {t_end:g} s")
    acc, prev, X0 = None, None, None
    with h5py.File(os.path.join(run_dir, writer + ".h5"), "r") as f:
        for i, (_, group, t) in enumerate(snaps):
            g = f[group]["material_points"]
            order = np.argsort(np.asarray(g["global_id"][...], dtype=np.int64), kind="stable")
            ncomp = g[field].shape[1] if len(g[field].shape) > 1 else 1
            s = np.asarray(g[field][...]).reshape(-1, ncomp)[order, component]
            if X0 is None:
                X0 = np.asarray(g["position"][...])[order]
                acc = np.zeros_like(s)
            else:
                acc += 0.5 * (ts[i] - ts[i - 1]) * (s + prev)
            prev = s
    return X0, acc / ts[-1], len(ts)
