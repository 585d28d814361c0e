"""Inputs of the one-dimensional verification cases: a column [0, W]^2 x [-D, 0] (W = a few h, so that the meshes
of a refinement series are similar), adiabatic lateral faces (the natural boundary condition: the problem stays
one-dimensional), a load on the top face z = 0, and a line of probes along the column's axis. Probes read the
LME field (sum_a N_a T_a) where the comparison is made; nodal values are LME coefficients, not field values."""

import csv
import os

import numpy as np

from hotm_inputs import fmt


def _param(name, typ, value):
    return f'<Parameter name="{name}" type="{typ}" value="{fmt(value)}"/>'


def material_xml(rho, c, k, latent=None, tm=None, sigma=None):
    """A constant-property material, or with latent heat (Temperature Dependent, constant c and k)."""
    if latent is None:
        return (f'<ParameterList name="Solid">{_param("Type", "string", "Constant Properties")}'
                f'{_param("Density", "double", rho)}{_param("Specific Heat", "double", c)}'
                f'{_param("Thermal Conductivity", "double", k)}</ParameterList>')
    return (f'<ParameterList name="Solid">{_param("Type", "string", "Temperature Dependent")}'
            f'{_param("Density", "double", rho)}{_param("Specific Heat", "double", c)}'
            f'{_param("Thermal Conductivity", "double", k)}{_param("Latent Heat", "double", latent)}'
            f'{_param("Melting Temperature", "double", tm)}{_param("Melting Smoothing Width", "double", sigma)}'
            f'</ParameterList>')


def top_dirichlet_xml(T, h):
    """Every node of the top face z = 0, its edges included (a box; a normal cone would leave the edge nodes
    out, whose normals are averages with the lateral faces')."""
    return (f'<ParameterList name="Top">{_param("Type", "string", "Prescribed Temperature")}'
            f'{_param("Temperature", "double", T)}{_param("Box Lower", "Array(double)", [-1.0, -1.0, -0.01 * h])}'
            f'{_param("Box Upper", "Array(double)", [1.0, 1.0, 1.0])}</ParameterList>')


def top_convection_xml(htc, ambient):
    return (f'<ParameterList name="Top">{_param("Type", "string", "Convection")}'
            f'{_param("Heat Transfer Coefficient", "double", htc)}{_param("Ambient Temperature", "double", ambient)}'
            f'{_param("Normal Direction", "Array(double)", [0.0, 0.0, 1.0])}{_param("Projected Area", "bool", True)}'
            f'</ParameterList>')


def column_input(path, *, h, width, depth, material, loads, T0, final_time, steps, run_dir, probe_depths,
                 probe_interval_steps=1, integrator="BDF2", gamma=None, newton_iterations=25,
                 fields_interval_steps=1000000, melt_pool=False):
    """Write the input; the probes sit on the axis x = y = W / 2 at the given depths (m, > 0). melt_pool: add a
    "Melt Pool" list (the column its substrate, each material's melting temperature), for molten_volume_m3."""
    w = width
    pts = []
    for d in probe_depths:
        pts += [0.5 * w, 0.5 * w, -float(d)]
    meshfree = f'<ParameterList name="Meshfree">{_param("Gamma", "double", gamma)}</ParameterList>' if gamma else ""
    pool = (f'<ParameterList name="Melt Pool">{_param("Substrate Regions", "Array(string)", ["Column"])}</ParameterList>'
            if melt_pool else "")
    xml = f"""<!-- Verification column (written by verification/lib/hotm_column.py). -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry"><ParameterList name="Column">{_param("Type", "string", "Box")}
    {_param("Lower Corner", "Array(double)", [0.0, 0.0, -depth])}{_param("Upper Corner", "Array(double)", [w, w, 0.0])}
    {_param("Element Size", "double", h)}</ParameterList></ParameterList>
  <ParameterList name="Materials">{material}</ParameterList>
  <ParameterList name="Regions"><ParameterList name="Column">{_param("Material", "string", "Solid")}
    {_param("Initial Temperature", "double", T0)}</ParameterList></ParameterList>
  <ParameterList name="Heat Fluxes">{loads}</ParameterList>
  {meshfree}
  {pool}
  <ParameterList name="Thermal Solver">{_param("Time Integrator", "string", integrator)}
    {_param("Newton Tolerance", "double", 1e-11)}{_param("Maximum Newton Iterations", "int", newton_iterations)}
    <ParameterList name="Linear Solver"><ParameterList name="Solver Parameters">
      {_param("Convergence Tolerance", "double", 1e-13)}{_param("Maximum Iterations", "int", 5000)}
    </ParameterList></ParameterList>
  </ParameterList>
  <ParameterList name="Time">{_param("Final Time", "double", final_time)}{_param("Time Step", "double", final_time / steps)}
  </ParameterList>
  <ParameterList name="Output">{_param("Run Directory", "string", run_dir)}
    <ParameterList name="fields">{_param("Type", "string", "XDMF")}{_param("Step Interval", "int", fields_interval_steps)}</ParameterList>
    <ParameterList name="axis">{_param("Type", "string", "Probes")}{_param("Points", "Array(double)", pts)}
      {_param("Step Interval", "int", probe_interval_steps)}</ParameterList>
  </ParameterList>
</ParameterList>
"""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        f.write(xml)
    return path


def read_probes(run_dir, name="axis"):
    """(times (nt,), depths (np,), values (nt, np)) from a Probes output; depth = -z."""
    rows = list(csv.DictReader(open(os.path.join(run_dir, name + ".csv"))))
    times = sorted({float(r["time_s"]) for r in rows})
    index = {t: i for i, t in enumerate(times)}
    n = max(int(r["probe"]) for r in rows) + 1
    vals = np.full((len(times), n), np.nan)
    depth = np.zeros(n)
    for r in rows:
        k = int(r["probe"])
        vals[index[float(r["time_s"])], k] = float(r["temperature_K"])
        depth[k] = -float(r["z_m"])
    return np.array(times), depth, vals
