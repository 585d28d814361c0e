#!/usr/bin/env python3
"""Writes the bad-input corpus (one XML per mistake) from a valid base input. Beside each <name>.xml,
<name>.expect holds the expected exit code and a fragment of the expected message (run_bad_inputs.py checks them).
Re-run after changing the base: python3 make_corpus.py"""
import os

BASE = """<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Block">
      <Parameter name="Type" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{1e-4, 1e-4, 1e-4}"/>
      <Parameter name="Element Size" type="double" value="5e-5"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="Steel">
      <Parameter name="Type" type="string" value="Constant Properties"/>
      <Parameter name="Density" type="double" value="8000"/>
      <Parameter name="Specific Heat" type="double" value="500"/>
      <Parameter name="Thermal Conductivity" type="double" value="20"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="Block"><Parameter name="Material" type="string" value="Steel"/></ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="Final Time" type="double" value="1e-6"/>
    <Parameter name="Time Step" type="double" value="1e-7"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="should_not_exist"/>
  </ParameterList>
</ParameterList>
"""

GMSH = """<ParameterList name="Block">
      <Parameter name="Type" type="string" value="Gmsh File"/>
      <Parameter name="File Name" type="string" value="MESH"/>
    </ParameterList>"""
BOX = BASE[BASE.index('<ParameterList name="Block">'):BASE.index('</ParameterList>\n  </ParameterList>\n  <ParameterList name="Materials">') + len('</ParameterList>')]


def sub(old, new, text=BASE):
    assert old in text, old
    return text.replace(old, new, 1)


def gmsh(path):
    return sub(BOX, GMSH.replace("MESH", path))


cases = {
    # name: (exit code, expected message fragment, text)
    "not_xml": (2, "not an XML file", "this is not XML\n"),
    "empty_file": (2, "the file is empty", ""),
    "truncated_xml": (2, "cannot parse the XML", BASE[: len(BASE) // 2]),
    "unbalanced_tags": (2, "cannot parse the XML", sub("</ParameterList>\n</ParameterList>", "</ParameterList>\n")),
    "bad_double_literal": (2, "value 'eight thousand' is not a number", sub('value="8000"', 'value="eight thousand"')),
    "bad_array_literal": (2, "is not an array", sub('value="{0, 0, 0}"', 'value="{0, 0"')),
    "int_overflow": (2, "is not an integer that fits in 32 bits", sub('<Parameter name="Time Step" type="double" value="1e-7"/>',
                     '<Parameter name="Time Step" type="double" value="1e-7"/><Parameter name="Maximum Steps" type="int" value="99999999999999999999"/>')),
    "unknown_parameter": (2, "unknown parameter (did you mean 'Final Time'?)", sub('name="Final Time"', 'name="Final Tme"')),
    "unknown_material_parameter": (2, "unknown parameter (did you mean 'Density'?)", sub('name="Density"', 'name="Densty"')),
    "unknown_sublist": (2, "unknown sublist (did you mean 'Materials'?)", sub('name="Materials"', 'name="Materals"')),
    "parameter_for_sublist": (2, "must be a sublist", sub('<ParameterList name="Time">\n    <Parameter name="Final Time" type="double" value="1e-6"/>\n    <Parameter name="Time Step" type="double" value="1e-7"/>\n  </ParameterList>',
                              '<Parameter name="Time" type="double" value="1"/>')),
    "wrong_type_string_for_double": (2, "has type 'string' but must be 'double'", sub('name="Time Step" type="double"', 'name="Time Step" type="string"')),
    "wrong_type_double_for_int": (2, "has type 'double' but must be 'int'", sub('<Parameter name="Time Step" type="double" value="1e-7"/>',
                                  '<Parameter name="Time Step" type="double" value="1e-7"/><Parameter name="Maximum Steps" type="double" value="10.5"/>')),
    "negative_density": (2, "value -8000 is out of range", sub('value="8000"', 'value="-8000"')),
    "zero_time_step": (2, "value 0 is out of range", sub('name="Time Step" type="double" value="1e-7"', 'name="Time Step" type="double" value="0"')),
    "nan_conductivity": (2, "not a finite number", sub('value="20"', 'value="nan"')),
    "missing_required_density": (2, "missing required parameter", sub('<Parameter name="Density" type="double" value="8000"/>', '')),
    "missing_geometry_list": (2, "missing required sublist", sub(BASE[BASE.index('  <ParameterList name="Geometry">'):BASE.index('  <ParameterList name="Materials">')], '')),
    "unknown_material_type": (2, "unknown Material Type 'Constant Propertys' (did you mean 'Constant Properties'?)", sub('"Constant Properties"', '"Constant Propertys"')),
    "unknown_geometry_type": (2, "unknown Geometry Type 'Cube'", sub('value="Box"', 'value="Cube"')),
    "unknown_output_type": (2, "unknown Output Type 'VTK'", sub('<Parameter name="Run Directory" type="string" value="should_not_exist"/>',
                            '<Parameter name="Run Directory" type="string" value="should_not_exist"/><ParameterList name="f"><Parameter name="Type" type="string" value="VTK"/></ParameterList>')),
    "missing_type": (2, "missing required parameter (which Geometry module to use)", sub('<Parameter name="Type" type="string" value="Box"/>', '')),
    "region_unknown_material": (2, "no material named 'Stel'", sub('value="Steel"', 'value="Stel"')),
    "region_not_mapped": (2, "does not map to a material", sub('<ParameterList name="Block"><Parameter name="Material" type="string" value="Steel"/></ParameterList>',
                          '<ParameterList name="Other"><Parameter name="Material" type="string" value="Steel"/></ParameterList>')),
    "box_upper_below_lower": (2, "Upper Corner", sub('value="{1e-4, 1e-4, 1e-4}"', 'value="{1e-4, -1e-4, 1e-4}"')),
    "box_corner_two_entries": (2, "Lower Corner", sub('value="{0, 0, 0}"', 'value="{0, 0}"')),
    "element_size_too_small": (2, "Element Size", sub('value="5e-5"', 'value="1e-9"')),
    "motion_two_components": (2, "has 2 entries", sub('<ParameterList name="Output">', '<ParameterList name="Prescribed Motion"><Parameter name="Velocity" type="Array(double)" value="{1, 2}"/></ParameterList>\n  <ParameterList name="Output">')),
    "missing_mesh_file": (3, "no_such_mesh.msh", gmsh("no_such_mesh.msh")),
    "mesh_not_gmsh": (3, "does not begin with $MeshFormat", gmsh("../data/mesh/bad/not_a_mesh.msh")),
    "mesh_version_22": (3, "unsupported MSH format version 2.2", gmsh("../data/mesh/bad/msh22.msh")),
    "mesh_truncated": (3, "the file is truncated", gmsh("../data/mesh/bad/truncated_nodes.msh")),
    "mesh_truncated_binary": (3, "truncated or corrupt", gmsh("../data/mesh/bad/truncated_binary.msh")),
    "mesh_undefined_node": (3, "which is not defined in $Nodes", gmsh("../data/mesh/bad/undefined_node.msh")),
    "mesh_nan_coordinate": (3, "non-finite coordinate", gmsh("../data/mesh/bad/nan_coordinate.msh")),
    "mesh_inverted_tet": (3, "are inverted", gmsh("../data/mesh/bad/inverted_tet.msh")),
    "mesh_degenerate_tet": (3, "are degenerate", gmsh("../data/mesh/bad/degenerate_tet.msh")),
    "mesh_no_tets": (3, "contains no tetrahedra", gmsh("../data/mesh/bad/triangles_only.msh")),
    "missing_plugin_library": (4, "does not exist", sub('<ParameterList name="Geometry">', '<ParameterList name="Plugins"><Parameter name="Libraries" type="Array(string)" value="{./no_such_plugin.so}"/></ParameterList>\n  <ParameterList name="Geometry">')),
    "plugin_not_a_library": (4, "cannot load plugin library", sub('<ParameterList name="Geometry">', '<ParameterList name="Plugins"><Parameter name="Libraries" type="Array(string)" value="{./make_corpus.py}"/></ParameterList>\n  <ParameterList name="Geometry">')),
    "plugin_registers_nothing": (4, "registered no module", sub('<ParameterList name="Geometry">', '<ParameterList name="Plugins"><Parameter name="Libraries" type="Array(string)" value="{libz.so.1}"/></ParameterList>\n  <ParameterList name="Geometry">')),
    "unknown_belos_solver": (2, "is not a Belos solver", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><ParameterList name="Linear Solver"><Parameter name="Solver Type" type="string" value="Conjugate Gradnt"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "cg_with_nonsymmetric_jacobian": (2, "needs a symmetric Jacobian", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><ParameterList name="Linear Solver"><Parameter name="Solver Type" type="string" value="CG"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "pseudoblock_cg_with_nonsymmetric_jacobian": (2, "'Solver Type' 'Pseudo Block cg' needs a symmetric Jacobian", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><ParameterList name="Linear Solver"><Parameter name="Solver Type" type="string" value="Pseudo Block cg"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "solver_parameter_misspelt": (2, "'Solver Parameters' has 'Convergence Tolerence' (did you mean 'Convergence Tolerance'?)", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><ParameterList name="Linear Solver"><ParameterList name="Solver Parameters"><Parameter name="Convergence Tolerence" type="double" value="1e-8"/></ParameterList></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "preconditioner_parameter_misspelt": (2, "'Preconditioner Parameters' were rejected by the Ifpack2 preconditioner 'RELAXATION' (for 'relaxation: sweps', did you mean 'relaxation: sweeps'?)", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><Parameter name="Integration Correction" type="string" value="None"/><ParameterList name="Linear Solver"><Parameter name="Preconditioner Type" type="string" value="RELAXATION"/><ParameterList name="Preconditioner Parameters"><Parameter name="relaxation: sweps" type="int" value="2"/></ParameterList></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "preconditioner_parameters_matrix_free": (2, "the matrix-free operator's preconditioner", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><ParameterList name="Linear Solver"><ParameterList name="Preconditioner Parameters"><Parameter name="relaxation: sweeps" type="int" value="2"/></ParameterList></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "prescribed_temperature_box_misses": (2, "selects no surface node: the bodies' surface spans x [0, 0.0001], y [0, 0.0001], z [0, 0.0001] m, the box is [0, 0.1] x [0, 0.1] x [0.1, 0.1] m", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Top"><Parameter name="Type" type="string" value="Prescribed Temperature"/><Parameter name="Temperature" type="double" value="500"/><Parameter name="Box Lower" type="Array(double)" value="{0, 0, 0.1}"/><Parameter name="Box Upper" type="Array(double)" value="{0.1, 0.1, 0.1}"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "prescribed_flux_normals_miss": (2, "HOTM -> Heat Fluxes -> Side", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Side"><Parameter name="Type" type="string" value="Prescribed Flux"/><Parameter name="Flux" type="double" value="1e6"/><Parameter name="Box Lower" type="Array(double)" value="{0, 0, 1e-4}"/><Parameter name="Normal Direction" type="Array(double)" value="{1, 0, 0}"/><Parameter name="Normal Max Angle" type="double" value="10"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "convection_box_misses": (2, "HOTM -> Heat Fluxes -> Cooling", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Cooling"><Parameter name="Type" type="string" value="Convection"/><Parameter name="Heat Transfer Coefficient" type="double" value="10"/><Parameter name="Ambient Temperature" type="double" value="300"/><Parameter name="Box Lower" type="Array(double)" value="{0, 0, 1e-3}"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "radiation_normals_miss": (2, "selects no surface node", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Glow"><Parameter name="Type" type="string" value="Radiation"/><Parameter name="Emissivity" type="double" value="0.5"/><Parameter name="Ambient Temperature" type="double" value="300"/><Parameter name="Box Upper" type="Array(double)" value="{1, 1, 5e-5}"/><Parameter name="Normal Direction" type="Array(double)" value="{0, 0, 1}"/><Parameter name="Normal Max Angle" type="double" value="10"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "node_set_misspelt": (2, "the mesh has no node set 'Botom' (did you mean 'Bottom'?)", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Held"><Parameter name="Type" type="string" value="Prescribed Temperature"/><Parameter name="Temperature" type="double" value="300"/><Parameter name="Node Set" type="string" value="Botom"/></ParameterList></ParameterList>\n  <ParameterList name="Time">', gmsh("../data/mesh/faces.msh"))),
    "node_set_on_generated_mesh": (2, "'Bottom': the mesh has no node sets", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Cooling"><Parameter name="Type" type="string" value="Convection"/><Parameter name="Heat Transfer Coefficient" type="double" value="10"/><Parameter name="Ambient Temperature" type="double" value="300"/><Parameter name="Node Set" type="string" value="Bottom"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "node_set_with_projected_area": (2, "'Projected Area' cannot be combined with 'Node Set'", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Heated"><Parameter name="Type" type="string" value="Prescribed Flux"/><Parameter name="Flux" type="double" value="1e6"/><Parameter name="Node Set" type="string" value="Lid"/><Parameter name="Normal Direction" type="Array(double)" value="{0, 0, 1}"/><Parameter name="Projected Area" type="bool" value="true"/></ParameterList></ParameterList>\n  <ParameterList name="Time">', gmsh("../data/mesh/faces.msh"))),
    "schwarz_parameter_misspelt": (2, "'Preconditioner Parameters' has 'schwarz: overlap levl', which the Ifpack2 preconditioner 'SCHWARZ' does not know (did you mean 'schwarz: overlap level'?)", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><Parameter name="Integration Correction" type="string" value="None"/><ParameterList name="Linear Solver"><Parameter name="Preconditioner Type" type="string" value="SCHWARZ"/><ParameterList name="Preconditioner Parameters"><Parameter name="schwarz: overlap levl" type="int" value="1"/></ParameterList></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "riluk_parameter_misspelt": (2, "'Preconditioner Parameters' has 'fact: iluk levl', which the Ifpack2 preconditioner 'RILUK' does not read", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><Parameter name="Integration Correction" type="string" value="None"/><ParameterList name="Linear Solver"><Parameter name="Preconditioner Type" type="string" value="RILUK"/><ParameterList name="Preconditioner Parameters"><Parameter name="fact: iluk levl" type="int" value="1"/></ParameterList></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "correction_with_assembled_operator": (2, "needs 'Operator' 'Matrix-Free'", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><Parameter name="Integration Correction" type="string" value="Variationally Consistent"/><ParameterList name="Linear Solver"><Parameter name="Preconditioner Type" type="string" value="RILUK"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "unknown_preconditioner": (2, "'ILU' is not allowed", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><ParameterList name="Linear Solver"><Parameter name="Preconditioner Type" type="string" value="ILU"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "scan_path_zero_speed": (2, "Path Speeds", sub('<ParameterList name="Time">', '<ParameterList name="Heat Fluxes"><ParameterList name="Laser"><Parameter name="Type" type="string" value="Gaussian Laser"/><Parameter name="Power" type="double" value="100"/><Parameter name="Absorptivity" type="double" value="0.3"/><Parameter name="Beam Radius" type="double" value="5e-5"/><Parameter name="Path Points" type="Array(double)" value="{0, 0, 1e-4, 1e-4, 0, 1e-4}"/><Parameter name="Path Speeds" type="Array(double)" value="{0}"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "negative_conductivity": (2, "out of range", sub('value="20"', 'value="-20"')),
    "table_not_increasing": (2, "'Specific Heat Values': temperatures must be strictly increasing", sub('<Parameter name="Type" type="string" value="Constant Properties"/>\n      <Parameter name="Density" type="double" value="8000"/>\n      <Parameter name="Specific Heat" type="double" value="500"/>',
        '<Parameter name="Type" type="string" value="Temperature Dependent"/>\n      <Parameter name="Density" type="double" value="8000"/>\n      <Parameter name="Specific Heat Temperatures" type="Array(double)" value="{300, 900, 600}"/><Parameter name="Specific Heat Values" type="Array(double)" value="{500, 600, 700}"/><Parameter name="Latent Heat" type="double" value="2e5"/><Parameter name="Melting Temperature" type="double" value="1700"/><Parameter name="Melting Smoothing Width" type="double" value="10"/>')),
    "adaptive_steps_out_of_order": (2, "are not in order", sub('<Parameter name="Time Step" type="double" value="1e-7"/>', '<Parameter name="Time Step" type="double" value="1e-7"/><Parameter name="Adaptive" type="bool" value="true"/><Parameter name="Minimum Time Step" type="double" value="1e-6"/></ParameterList>\n  <ParameterList name="Thermal Solver">')),
    "heat_flux_without_thermal_solver": (2, "no \"Thermal Solver\"", sub('<ParameterList name="Time">', '<ParameterList name="Heat Fluxes"><ParameterList name="Top"><Parameter name="Type" type="string" value="Uniform Flux"/><Parameter name="Flux" type="double" value="1e6"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "melt_pool_without_thermal_solver": (2, "melt-pool metrics are asked for", sub('<ParameterList name="Time">', '<ParameterList name="Melt Pool"><Parameter name="Substrate Regions" type="Array(string)" value="{Block}"/></ParameterList>\n  <ParameterList name="Time">')),
    "melt_pool_unknown_substrate_region": (2, "no region named 'Blok' in the mesh (did you mean 'Block'?)", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Melt Pool"><Parameter name="Substrate Regions" type="Array(string)" value="{Blok}"/></ParameterList>\n  <ParameterList name="Time">')),
    "material_file_missing": (2, "cannot be read", sub('<Parameter name="Type" type="string" value="Constant Properties"/>\n      <Parameter name="Density" type="double" value="8000"/>\n      <Parameter name="Specific Heat" type="double" value="500"/>\n      <Parameter name="Thermal Conductivity" type="double" value="20"/>', '<Parameter name="File" type="string" value="no_such_material.xml"/>')),
    "material_file_with_parameters": (2, "is given together with other parameters", sub('<Parameter name="Type" type="string" value="Constant Properties"/>', '<Parameter name="File" type="string" value="../../xml_inputs/materials/Al6061.xml"/><Parameter name="Type" type="string" value="Constant Properties"/>')),
    "probes_without_points": (2, "no probes", sub('<Parameter name="Run Directory" type="string" value="should_not_exist"/>', '<Parameter name="Run Directory" type="string" value="should_not_exist"/><ParameterList name="p"><Parameter name="Type" type="string" value="Probes"/></ParameterList>')),
    "stationary_path_two_points": (2, "exactly one point", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Laser"><Parameter name="Type" type="string" value="Gaussian Laser"/><Parameter name="Power" type="double" value="100"/><Parameter name="Absorptivity" type="double" value="0.3"/><Parameter name="Beam Radius" type="double" value="5e-5"/><Parameter name="Path Type" type="string" value="Stationary"/><Parameter name="Path Points" type="Array(double)" value="{0, 0, 1e-4, 1e-4, 0, 1e-4}"/><Parameter name="Dwell Time" type="double" value="1e-3"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "run_directory_parent_is_file": (5, "is not a directory", sub('value="should_not_exist"', 'value="make_corpus.py/should_not_exist"')),
    "run_directory_not_writable": (5, "cannot create", sub('value="should_not_exist"', 'value="/proc/hotm_should_not_exist"')),
    "run_directory_exists": (5, "already exists", sub('value="should_not_exist"', 'value="existing_run"')),
    "run_directory_not_hotm": (5, "was not made by HOTM", sub('<Parameter name="Run Directory" type="string" value="should_not_exist"/>',
                               '<Parameter name="Run Directory" type="string" value="existing_run"/><Parameter name="Overwrite" type="bool" value="true"/>')),
}

# Mechanics: a "Mechanics" list, a stress model per region. MECH(model parameters, mechanics parameters, region
# extra) builds the input.
def mech(model='<Parameter name="Type" type="string" value="Thermo Elastic"/><Parameter name="Bulk Modulus" type="double" value="1.6e11"/><Parameter name="Poisson\'s Ratio" type="double" value="0.3"/>',
         mechanics='', region='<Parameter name="Stress Model" type="string" value="Elastic"/>', temperature=''):
    t = sub('<ParameterList name="Block"><Parameter name="Material" type="string" value="Steel"/></ParameterList>',
            '<ParameterList name="Block"><Parameter name="Material" type="string" value="Steel"/>' + region + temperature + '</ParameterList>')
    return sub('<ParameterList name="Time">', '<ParameterList name="Stress Models"><ParameterList name="Elastic">' + model +
               '</ParameterList></ParameterList>\n  <ParameterList name="Mechanics">' + mechanics + '</ParameterList>\n  <ParameterList name="Time">', t)

J2 = ('<Parameter name="Type" type="string" value="J2 Thermo Visco Plastic"/><Parameter name="Bulk Modulus" type="double" value="1.6e11"/>'
      '<Parameter name="Poisson\'s Ratio" type="double" value="0.3"/><Parameter name="Yield Stress" type="double" value="{}"/>')
cases.update({
    "mech_negative_bulk_modulus": (2, "value -160000000000 is out of range", mech(model='<Parameter name="Type" type="string" value="Thermo Elastic"/><Parameter name="Bulk Modulus" type="double" value="-1.6e11"/><Parameter name="Poisson\'s Ratio" type="double" value="0.3"/>')),
    "mech_zero_bulk_modulus": (2, "value 0 is out of range", mech(model='<Parameter name="Type" type="string" value="Thermo Elastic"/><Parameter name="Bulk Modulus" type="double" value="0"/><Parameter name="Poisson\'s Ratio" type="double" value="0.3"/>')),
    "mech_poisson_above_half": (2, "value 0.5 is out of range", mech(model='<Parameter name="Type" type="string" value="Thermo Elastic"/><Parameter name="Bulk Modulus" type="double" value="1.6e11"/><Parameter name="Poisson\'s Ratio" type="double" value="0.5"/>')),
    "mech_poisson_below_minus_one": (2, "value -1 is out of range", mech(model='<Parameter name="Type" type="string" value="Thermo Elastic"/><Parameter name="Bulk Modulus" type="double" value="1.6e11"/><Parameter name="Poisson\'s Ratio" type="double" value="-1"/>')),
    "mech_negative_yield_stress": (2, "value -100000000 is out of range", mech(model=J2.format("-1e8"))),
    "mech_fixed_step_above_cfl": (2, "is above the stable (CFL) step", mech(mechanics='<Parameter name="Fixed Time Step" type="double" value="1e-6"/>')),
    "mech_region_without_stress_model": (2, "missing: \"Mechanics\" is on, so every region needs a stress model", mech(region='')),
    "mech_region_unknown_stress_model": (2, "no stress model named 'Elastc' in \"Stress Models\" (did you mean 'Elastic'?)", mech(region='<Parameter name="Stress Model" type="string" value="Elastc"/>')),
    "mech_liquid_without_viscosity": (2, "above the solidus", mech(temperature='<Parameter name="Initial Temperature" type="double" value="2000"/>').replace('<Parameter name="Type" type="string" value="Constant Properties"/>\n      <Parameter name="Density" type="double" value="8000"/>\n      <Parameter name="Specific Heat" type="double" value="500"/>',
        '<Parameter name="Type" type="string" value="Temperature Dependent"/>\n      <Parameter name="Density" type="double" value="8000"/>\n      <Parameter name="Specific Heat" type="double" value="500"/><Parameter name="Latent Heat" type="double" value="2e5"/><Parameter name="Melting Temperature" type="double" value="1700"/><Parameter name="Melting Smoothing Width" type="double" value="10"/>')),
    "mech_stress_models_without_mechanics": (2, "stress models are given but there is no \"Mechanics\" list", mech().replace('<ParameterList name="Mechanics"></ParameterList>\n', '').replace('<Parameter name="Stress Model" type="string" value="Elastic"/>', '')),
    "mech_gravity_two_entries": (2, "has 2 entries", mech(mechanics='<Parameter name="Gravity" type="Array(double)" value="{0, -9.81}"/>')),
    "mech_bc_misses": (2, "selects no surface node", mech(mechanics='<ParameterList name="Boundary Conditions"><ParameterList name="Base"><Parameter name="Box Lower" type="Array(double)" value="{0, 0, 1}"/><Parameter name="Box Upper" type="Array(double)" value="{1, 1, 2}"/></ParameterList></ParameterList>')),
    "mech_bc_bad_component": (2, "has 'w'", mech(mechanics='<ParameterList name="Boundary Conditions"><ParameterList name="Base"><Parameter name="Components" type="string" value="xw"/></ParameterList></ParameterList>')),
})

here = os.path.dirname(os.path.abspath(__file__))
for name, (code, msg, text) in cases.items():
    with open(os.path.join(here, name + ".xml"), "w") as f:
        f.write(text)
    with open(os.path.join(here, name + ".expect"), "w") as f:
        f.write(f"{code}\n{msg}\n")
print(len(cases), "bad inputs written")
