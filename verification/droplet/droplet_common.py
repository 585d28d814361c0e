"""Shared pieces of the droplet suite (verification/droplet): the input of liquid bodies under surface tension
(a Newtonian liquid, weakly compressible, isothermal above its melting temperature) and readers of the surface
nodes, the pressure and the speeds in fields.h5.

Surface nodes are recognised in the output by a non-zero `surface_area_vector` (written with the tractions: the
current area vector b_a of a surface node, zero elsewhere); `surface_curvature` holds the fitted K there.
"""

import math
import os

import numpy as np

import hotm_results as hr
from hotm_inputs import fmt

RHO = 4430.0        # kg/m^3, Ti-6Al-4V (the paper's Table 1)
SIGMA = 1.53        # N/m, the paper's Table 1


def p(name, typ, value):
    return f'<Parameter name="{name}" type="{typ}" value="{fmt(value)}"/>'


def drop_input(path, run_dir, *, geometries, bulk_modulus, viscosity, neighbourhood, final_time,
               method="Spherical Quadric", sigma=SIGMA, rho=RHO, fields_time_interval=None,
               fields_step_interval=None, max_steps=None, history_interval=10, artificial_viscosity=True,
               corrected_gradients=True, comment=""):
    """geometries: list of (name, {parameter: value}) for the Geometry list (one region each, all liquid)."""
    def plist(name, params):
        body = "".join(p(k, "string" if isinstance(v, str) else "Array(double)" if isinstance(v, (list, tuple))
                         else "double", list(v) if isinstance(v, (list, tuple)) else v) for k, v in params.items())
        return f'<ParameterList name="{name}">{body}</ParameterList>'
    geo = "".join(plist(n, g) for n, g in geometries)
    regions = "".join(plist(n, {"Material": "Liquid", "Stress Model": "Liquid", "Initial Temperature": 2000.0})
                      for n, _ in geometries)
    if fields_time_interval is not None:
        writer = p("Time Interval", "double", float(fields_time_interval))
    elif fields_step_interval is not None:
        writer = p("Step Interval", "int", int(fields_step_interval))
    else:
        writer = p("Step Interval", "int", 100000000)
    steps = p("Maximum Steps", "int", int(max_steps)) if max_steps else ""
    xml = f"""<!-- {comment or 'Droplet verification'} (written by verification/droplet/droplet_common.py). -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">{geo}</ParameterList>
  <ParameterList name="Materials">{plist("Liquid", {"Type": "Constant Properties", "Density": rho,
      "Specific Heat": 700.0, "Thermal Conductivity": 30.0, "Melting Temperature": 1900.0})}</ParameterList>
  <ParameterList name="Stress Models">{plist("Liquid", {"Type": "Newtonian Liquid", "Bulk Modulus": bulk_modulus,
      "Viscosity": viscosity})}</ParameterList>
  <ParameterList name="Regions">{regions}</ParameterList>
  <ParameterList name="Mechanics">{p("Artificial Viscosity", "bool", bool(artificial_viscosity))}
    {p("Corrected Gradients", "bool", bool(corrected_gradients))}</ParameterList>
  <ParameterList name="Tractions">{plist("Surface Tension", {"Type": "Surface Tension", "Surface Tension": sigma,
      "Curvature Neighbourhood": neighbourhood, "Curvature Method": method})}</ParameterList>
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


def surface_nodes(run_dir, snapshot=-1):
    """Positions (n x 3), curvature K (n), velocities (n x 3) and body ids of the surface nodes; the time."""
    n = hr.read_nodes(run_dir, snapshot, fields=["surface_curvature", "surface_area_vector", "velocity", "body_id"])
    K = np.asarray(n["surface_curvature"], float).reshape(-1)
    s = np.linalg.norm(np.asarray(n["surface_area_vector"], float).reshape(-1, 3), axis=1) > 0.0
    return (np.asarray(n["position"], float)[s], K[s], np.asarray(n["velocity"], float).reshape(-1, 3)[s],
            np.asarray(n["body_id"], float).reshape(-1)[s].astype(int), n["time"])


def max_node_speed(run_dir, snapshot=-1):
    n = hr.read_nodes(run_dir, snapshot, fields=["velocity"])
    return float(np.max(np.linalg.norm(np.asarray(n["velocity"], float).reshape(-1, 3), axis=1))), n["time"]


def mean_pressure(run_dir, snapshot=-1):
    """Volume-weighted mean of -tr(sigma)/3 over the material points (Pa), and the time."""
    mp = hr.read_material_points(run_dir, snapshot, fields=["stress", "volume"])
    s = np.asarray(mp["stress"], float).reshape(-1, 9)
    V = np.asarray(mp["volume"], float).reshape(-1)
    pr = -(s[:, 0] + s[:, 4] + s[:, 8]) / 3.0
    return float(np.sum(pr * V) / np.sum(V)), mp["time"]


def equal_volume_radius(volume):
    return (3.0 * volume / (4.0 * math.pi)) ** (1.0 / 3.0)


# ---- cases d and e (appended): a general liquid input, the second moment of a body, extrema of a signal ----

def _plist(name, params):
    def one(k, v):
        if isinstance(v, bool):
            return p(k, "bool", v)
        if isinstance(v, int):
            return p(k, "int", v)
        if isinstance(v, str):
            return p(k, "string", v)
        if isinstance(v, (list, tuple)):
            return p(k, "Array(double)", [float(x) for x in v])
        if isinstance(v, dict):
            return _plist(k, v)
        return p(k, "double", float(v))
    return f'<ParameterList name="{name}">' + "".join(one(k, v) for k, v in params.items()) + "</ParameterList>"


def liquid_input(path, run_dir, *, geometries, material, stress_model, regions, mechanics, tractions, final_time,
                 time_step=None, heat_fluxes=None, thermal_solver=None, velocity_bcs=(), fields_time_interval=None,
                 history_interval=10, comment=""):
    """One liquid body set-up, every list given as {parameter: value} dicts (bool, int, str, list, float map to
    the XML types, a dict to a sublist). geometries: [(name, params)]; regions: {region name: params} (each gets Material "Liquid",
    Stress Model "Liquid" unless given); tractions / heat_fluxes: [(name, params)]; velocity_bcs: [(name,
    params)] under Mechanics/Boundary Conditions; thermal_solver: params of "Thermal Solver" (None: no conduction,
    the temperatures stay as initialised)."""
    geo = "".join(_plist(n, g) for n, g in geometries)
    regs = "".join(_plist(n, {"Material": "Liquid", "Stress Model": "Liquid", **r}) for n, r in regions.items())
    bcs = ("<ParameterList name=\"Boundary Conditions\">" + "".join(_plist(n, b) for n, b in velocity_bcs)
           + "</ParameterList>") if velocity_bcs else ""
    mech = _plist("Mechanics", mechanics).replace("</ParameterList>", bcs + "</ParameterList>") if bcs else \
        _plist("Mechanics", mechanics)
    trac = "".join(_plist(n, t) for n, t in tractions)
    heat = ("<ParameterList name=\"Heat Fluxes\">" + "".join(_plist(n, f) for n, f in heat_fluxes)
            + "</ParameterList>") if heat_fluxes else ""
    thermal = _plist("Thermal Solver", thermal_solver) if thermal_solver is not None else ""
    writer = p("Time Interval", "double", float(fields_time_interval)) if fields_time_interval else \
        p("Step Interval", "int", 100000000)
    xml = f"""<!-- {comment or 'Droplet verification'} (written by verification/droplet/droplet_common.py). -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">{geo}</ParameterList>
  <ParameterList name="Materials">{_plist("Liquid", material)}</ParameterList>
  <ParameterList name="Stress Models">{_plist("Liquid", stress_model)}</ParameterList>
  <ParameterList name="Regions">{regs}</ParameterList>
  {mech}
  <ParameterList name="Tractions">{trac}</ParameterList>
  {heat}{thermal}
  <ParameterList name="Time">{p("Final Time", "double", final_time)}{p("Time Step", "double", time_step or final_time)}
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


def quadrupole_moment(run_dir, snapshot):
    """Q = sum_p V_p (z^2 - (x^2 + y^2)/2) / sum_p V_p r^2 about the volume centroid of the material points (the
    l = 2 axisymmetric shape moment about z: 0 for a sphere, eps + O(eps^2) for r = R (1 + eps P_2(cos theta))), and the time."""
    mp = hr.read_material_points(run_dir, snapshot, fields=["volume"])
    x = np.asarray(mp["position"], float)
    V = np.asarray(mp["volume"], float).reshape(-1)
    x = x - np.average(x, axis=0, weights=V)
    r2 = np.sum(x * x, axis=1)
    q = x[:, 2] ** 2 - 0.5 * (x[:, 0] ** 2 + x[:, 1] ** 2)
    return float(np.sum(V * q) / np.sum(V * r2)), mp["time"]


def extrema(t, y):
    """Interior local extrema of a sampled signal (parabola through the three samples about each): times, values."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    ts, ys = [], []
    for i in range(1, len(y) - 1):
        if (y[i] - y[i - 1]) * (y[i + 1] - y[i]) < 0.0:
            t0, t1, t2 = t[i - 1], t[i], t[i + 1]
            a = np.polyfit([t0 - t1, 0.0, t2 - t1], [y[i - 1], y[i], y[i + 1]], 2)
            dt = -a[1] / (2.0 * a[0]) if a[0] != 0 else 0.0
            ts.append(t1 + dt)
            ys.append(np.polyval(a, dt))
    return np.array(ts), np.array(ys)
