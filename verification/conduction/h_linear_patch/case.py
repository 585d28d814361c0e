"""Case h: the linear patch test. A steady linear temperature must be reproduced to round-off."""

import math
import os

import numpy as np

from hotm_column import material_xml
from hotm_inputs import fmt, refinement_series
from hotm_results import read_material_points

NAME = "h_linear_patch"

K, RHO, C = 20.0, 8000.0, 500.0  # W/(m K), kg/m^3, J/(kg K)
Q = 1.0e7                        # W/m^2 into the top face
TB = 300.0                       # K, bottom face
LX, LY, D = 60.0e-6, 40.0e-6, 100.0e-6
H_COARSE = 20.0e-6
RISE = Q * D / K                 # 50 K across the block

DESCRIPTION = f"""\
A block [0, {LX * 1e6:g}] x [0, {LY * 1e6:g}] x [-{D * 1e6:g}, 0] um (an unstructured Gmsh mesh) with a flux q = {Q:g} W/m^2
into its top face ("Prescribed Flux", Projected Area), T = {TB:g} K on its bottom face ("Prescribed Temperature")
and adiabatic sides. Three backward Euler steps of 10^4 s (each 5 10^6 diffusion times D^2 / alpha) reach the steady state to round-off, the linear
T = {TB:g} K + q (z + D) / k (a rise of {RISE:g} K). Every linear field lies in the LME space, so a consistent
Galerkin scheme reproduces it exactly; the plain one-point quadrature does not (docs/thermal.md).

- `top_mean`: mean temperature of the material points in the top layer (depth < h/2), against the exact mean at
  the same points; rel_error is max over all material points of |T - T_exact| / rise (the patch-test error)."""

PARAMETERS = {
    "k, rho, c": f"{K:g} W/(m K), {RHO:g} kg/m^3, {C:g} J/(kg K)",
    "loads": f"q = {Q:g} W/m^2 on z = 0, T = {TB:g} K on z = -{D * 1e6:g} um",
    "time": "three backward Euler steps of 1e4 s",
    "solver": "Integration Correction 'Variationally Consistent' (the default) to 1e-12, GMRES 1e-13 (non-symmetric Jacobian), Newton 1e-11",
}

JUSTIFICATION = """\
Tolerance 1e-8 of the rise at every resolution: with the integration correction the scheme is exact for linear
fields, so what is left is the solvers' (GMRES 1e-13, Newton 1e-11; the correction's CG, run here to 1e-12
relative with "Integration Correction Tolerance", leaves the constraint violated by ~1e-12 of its size) and
round-off: 7.2e-14 to 1.0e-13 of the rise is measured on 1 and 2 ranks (2026-12-22; 4e-13 to 2e-12 on 2026-12-16). At the default correction tolerance 1e-4
the same block measured 1.3e-6, 1.8e-6, 3.0e-6 (2e-8 at 1e-6, 2.5e-5 at 1e-3, 1e-3 at 1e-2).
Without the correction ("Integration Correction" "None") the same block measured a maximum error of 1.9%, 1.3%, 1.6% of
the rise (h = 20, 14, 10 um), and a Dirichlet-Dirichlet column 0.82%, 0.27%, 0.11% in L2 (verification/README.md).
No order: the error is not a discretization error."""


def resolutions(level):
    return refinement_series(H_COARSE, level)


def _p(name, typ, value):
    return f'<Parameter name="{name}" type="{typ}" value="{fmt(value)}"/>'


def write_input(h, run_dir, path):
    xml = f"""<!-- Verification case h (written by verification/conduction/h_linear_patch/case.py). -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry"><ParameterList name="Block">{_p("Type", "string", "Box")}
    {_p("Lower Corner", "Array(double)", [0.0, 0.0, -D])}{_p("Upper Corner", "Array(double)", [LX, LY, 0.0])}
    {_p("Element Size", "double", h)}</ParameterList></ParameterList>
  <ParameterList name="Materials">{material_xml(RHO, C, K)}</ParameterList>
  <ParameterList name="Regions"><ParameterList name="Block">{_p("Material", "string", "Solid")}
    {_p("Initial Temperature", "double", TB)}</ParameterList></ParameterList>
  <ParameterList name="Heat Fluxes">
    <ParameterList name="Top">{_p("Type", "string", "Prescribed Flux")}{_p("Flux", "double", Q)}
      {_p("Normal Direction", "Array(double)", [0.0, 0.0, 1.0])}{_p("Projected Area", "bool", True)}</ParameterList>
    <ParameterList name="Bottom">{_p("Type", "string", "Prescribed Temperature")}{_p("Temperature", "double", TB)}
      {_p("Box Lower", "Array(double)", [-1.0, -1.0, -1.0])}{_p("Box Upper", "Array(double)", [1.0, 1.0, -D + 0.01 * h])}
    </ParameterList>
  </ParameterList>
  <ParameterList name="Thermal Solver">{_p("Time Integrator", "string", "Backward Euler")}
    {_p("Newton Tolerance", "double", 1e-11)}
    {_p("Integration Correction Tolerance", "double", 1e-12)}
    <ParameterList name="Linear Solver"><ParameterList name="Solver Parameters">
      {_p("Convergence Tolerance", "double", 1e-13)}{_p("Maximum Iterations", "int", 5000)}
    </ParameterList></ParameterList>
  </ParameterList>
  <ParameterList name="Time">{_p("Final Time", "double", 3.0e4)}{_p("Time Step", "double", 1.0e4)}</ParameterList>
  <ParameterList name="Output">{_p("Run Directory", "string", run_dir)}
    <ParameterList name="fields">{_p("Type", "string", "XDMF")}{_p("Step Interval", "int", 1)}</ParameterList>
  </ParameterList>
</ParameterList>
"""
    with open(path, "w") as f:
        f.write(xml)


def evaluate(run_dir, h):
    mp = read_material_points(run_dir, -1, fields=["temperature"])
    z = mp["position"][:, 2]
    sim = mp["temperature"]
    ref = TB + Q * (z + D) / K
    top = -z < 0.5 * h
    if top.sum() < 4:
        raise RuntimeError(f"only {int(top.sum())} material points in the top layer")
    err = float(np.max(np.abs(sim - ref))) / RISE
    profile = dict(x=-z * 1e6, y=sim, x_ref=np.array([0.0, D * 1e6]), y_ref=np.array([TB + RISE, TB]),
                   xlabel="depth below the heated face (um)", ylabel="T (K)",
                   title="steady temperature, all material points", label="HOTM material points",
                   label_ref="exact (linear)", y_exact=ref, error_label="HOTM - exact (K)")
    return [dict(quantity="top_mean", value=float(np.mean(sim[top])), reference=float(np.mean(ref[top])),
                 rel_error=err, tolerance=1e-8, asserted_at="every", min_order=None, profile=profile)]
