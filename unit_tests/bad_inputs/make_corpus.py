#!/usr/bin/env python3
"""Writes the bad-input corpus (one XML per mistake) from a valid base input. Beside each <name>.xml,
<name>.expect holds the expected exit code (first line) and the pattern of the whole expected message (one
regular expression per line of the message, each matching its whole line; run_bad_inputs.py checks them).
The patterns spell out what is wrong (the problem line), not only which parameter; @INPUT@, @DIR@, @DATA@ and
@WORK@ stand for the input file, its directory, unit_tests/data and the directory hotm runs in. Only lists that
Trilinos owns (Belos' solver names and parameters, Teuchos' own text) are left to '.+'.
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
    # name: (exit code, pattern of the whole message (lines joined by \n), text)
    "not_xml": (2, 'hotm: input error in \'@INPUT@\'\n  problem:   not an XML file \\(the first character is \'t\'\\)\n  allowed:   a Teuchos XML <ParameterList name="HOTM"> \\.\\.\\. </ParameterList>', "this is not XML\n"),
    "empty_file": (2, 'hotm: input error in \'@INPUT@\'\n  problem:   the file is empty\n  allowed:   a Teuchos XML <ParameterList name="HOTM"> \\.\\.\\. </ParameterList>', ""),
    "truncated_xml": (2, "hotm: input error in '@INPUT@'\n  problem:   cannot parse the XML: XML parse error at line 14: EOF before start element was terminated\n  allowed:   well-formed XML holding one <ParameterList>, with <Parameter name=\\.\\.\\. type=\\.\\.\\. value=\\.\\.\\./> entries of type double, int, bool, string, Array\\(double\\), Array\\(string\\)", BASE[: len(BASE) // 2]),
    "unbalanced_tags": (2, "hotm: input error in '@INPUT@'\n  problem:   cannot parse the XML: XML parse error at line 29: file ended before closing element 'ParameterList' from line 1\n  allowed:   well-formed XML holding one <ParameterList>, with <Parameter name=\\.\\.\\. type=\\.\\.\\. value=\\.\\.\\./> entries of type double, int, bool, string, Array\\(double\\), Array\\(string\\)", sub("</ParameterList>\n</ParameterList>", "</ParameterList>\n")),
    "bad_double_literal": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Materials -> Steel\n  parameter: Density\n  problem:   value 'eight thousand' is not a number\n  allowed:   a decimal number such as 8000, 0\\.5 or 1\\.5e-3", sub('value="8000"', 'value="eight thousand"')),
    "bad_array_literal": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Geometry -> Block\n  parameter: Lower Corner\n  problem:   value '\\{0, 0' is not an array\n  allowed:   a braced, comma-separated list such as \\{0, 1e-3, 2\\.5\\}", sub('value="{0, 0, 0}"', 'value="{0, 0"')),
    "int_overflow": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Time\n  parameter: Maximum Steps\n  problem:   value '99999999999999999999' is not an integer that fits in 32 bits\n  allowed:   an integer between -2147483648 and 2147483647", sub('<Parameter name="Time Step" type="double" value="1e-7"/>',
                     '<Parameter name="Time Step" type="double" value="1e-7"/><Parameter name="Maximum Steps" type="int" value="99999999999999999999"/>')),
    "unknown_parameter": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Time\n  parameter: Final Tme\n  problem:   unknown parameter \\(did you mean 'Final Time'\\?\\)\n  allowed:   the parameters 'Final Time', 'Time Step', 'Maximum Steps', 'Adaptive', 'Maximum Temperature Change', 'Minimum Time Step', 'Maximum Time Step', 'Growth Factor'", sub('name="Final Time"', 'name="Final Tme"')),
    "unknown_material_parameter": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Materials -> Steel\n  parameter: Densty\n  problem:   unknown parameter \\(did you mean 'Density'\\?\\)\n  allowed:   the parameters 'Type', 'Density', 'Specific Heat', 'Thermal Conductivity', 'Melting Temperature'", sub('name="Density"', 'name="Densty"')),
    "unknown_sublist": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM\n  parameter: Materals\n  problem:   unknown sublist \\(did you mean 'Materials'\\?\\)\n  allowed:   the parameters 'Plugins \\(sublist\\)', 'Geometry \\(sublist\\)', 'Materials \\(sublist\\)', 'Stress Models \\(sublist\\)', 'Mechanics \\(sublist\\)', 'Regions \\(sublist\\)', 'Tractions \\(sublist\\)', 'Heat Fluxes \\(sublist\\)', 'Time \\(sublist\\)', 'Prescribed Motion \\(sublist\\)', 'Meshfree \\(sublist\\)', 'Thermal Solver \\(sublist\\)', 'Melt Pool \\(sublist\\)', 'Output \\(sublist\\)', 'Checkpoint \\(sublist\\)'", sub('name="Materials"', 'name="Materals"')),
    "parameter_for_sublist": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM\n  parameter: Time\n  problem:   must be a sublist \\(<ParameterList name=\"Time\">\\), not a parameter\n  allowed:   the parameters 'Plugins \\(sublist\\)', 'Geometry \\(sublist\\)', 'Materials \\(sublist\\)', 'Stress Models \\(sublist\\)', 'Mechanics \\(sublist\\)', 'Regions \\(sublist\\)', 'Tractions \\(sublist\\)', 'Heat Fluxes \\(sublist\\)', 'Time \\(sublist\\)', 'Prescribed Motion \\(sublist\\)', 'Meshfree \\(sublist\\)', 'Thermal Solver \\(sublist\\)', 'Melt Pool \\(sublist\\)', 'Output \\(sublist\\)', 'Checkpoint \\(sublist\\)'", sub('<ParameterList name="Time">\n    <Parameter name="Final Time" type="double" value="1e-6"/>\n    <Parameter name="Time Step" type="double" value="1e-7"/>\n  </ParameterList>',
                              '<Parameter name="Time" type="double" value="1"/>')),
    "wrong_type_string_for_double": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Time\n  parameter: Time Step\n  problem:   has type 'string' but must be 'double'\n  allowed:   a value of type double > 0 \\(s\\)", sub('name="Time Step" type="double"', 'name="Time Step" type="string"')),
    "wrong_type_double_for_int": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Time\n  parameter: Maximum Steps\n  problem:   has type 'double' but must be 'int'\n  allowed:   a value of type int > 0", sub('<Parameter name="Time Step" type="double" value="1e-7"/>',
                                  '<Parameter name="Time Step" type="double" value="1e-7"/><Parameter name="Maximum Steps" type="double" value="10.5"/>')),
    "negative_density": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Materials -> Steel\n  parameter: Density\n  problem:   value -8000 is out of range\n  allowed:   a value of type double > 0 \\(kg/m\\^3\\)", sub('value="8000"', 'value="-8000"')),
    "zero_time_step": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Time\n  parameter: Time Step\n  problem:   value 0 is out of range\n  allowed:   a value of type double > 0 \\(s\\)", sub('name="Time Step" type="double" value="1e-7"', 'name="Time Step" type="double" value="0"')),
    "nan_conductivity": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Materials -> Steel\n  parameter: Thermal Conductivity\n  problem:   value is not a finite number\n  allowed:   a value of type double > 0 \\(W/\\(m K\\)\\)", sub('value="20"', 'value="nan"')),
    "missing_required_density": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Materials -> Steel\n  parameter: Density\n  problem:   missing required parameter \\(Mass density in the reference configuration\\.\\)\n  allowed:   a value of type double > 0 \\(kg/m\\^3\\)", sub('<Parameter name="Density" type="double" value="8000"/>', '')),
    "missing_geometry_list": (2, 'hotm: input error in \'@INPUT@\'\n  list:      HOTM\n  parameter: Geometry\n  problem:   missing required sublist\n  allowed:   a <ParameterList name="Geometry">', sub(BASE[BASE.index('  <ParameterList name="Geometry">'):BASE.index('  <ParameterList name="Materials">')], '')),
    "unknown_material_type": (2, 'hotm: input error in \'@INPUT@\'\n  list:      HOTM -> Materials -> Steel\n  parameter: Type\n  problem:   unknown Material Type \'Constant Propertys\' \\(did you mean \'Constant Properties\'\\?\\)\n  allowed:   one of the registered Material Types: \'Constant Properties\', \'Temperature Dependent\'; a plugin library listed under "Plugins" can add more \\(hotm --list-types shows them\\)', sub('"Constant Properties"', '"Constant Propertys"')),
    "unknown_geometry_type": (2, 'hotm: input error in \'@INPUT@\'\n  list:      HOTM -> Geometry -> Block\n  parameter: Type\n  problem:   unknown Geometry Type \'Cube\'\n  allowed:   one of the registered Geometry Types: \'Box\', \'Filleted Cube\', \'Gmsh File\', \'Powder Bed\', \'Sphere\'; a plugin library listed under "Plugins" can add more \\(hotm --list-types shows them\\)', sub('value="Box"', 'value="Cube"')),
    "unknown_output_type": (2, 'hotm: input error in \'@INPUT@\'\n  list:      HOTM -> Output -> f\n  parameter: Type\n  problem:   unknown Output Type \'VTK\'\n  allowed:   one of the registered Output Types: \'Probes\', \'XDMF\'; a plugin library listed under "Plugins" can add more \\(hotm --list-types shows them\\)', sub('<Parameter name="Run Directory" type="string" value="should_not_exist"/>',
                            '<Parameter name="Run Directory" type="string" value="should_not_exist"/><ParameterList name="f"><Parameter name="Type" type="string" value="VTK"/></ParameterList>')),
    "missing_type": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Geometry -> Block\n  parameter: Type\n  problem:   missing required parameter \\(which Geometry module to use\\)\n  allowed:   one of the registered Geometry Types: 'Box', 'Filleted Cube', 'Gmsh File', 'Powder Bed', 'Sphere'", sub('<Parameter name="Type" type="string" value="Box"/>', '')),
    "region_unknown_material": (2, 'hotm: input error in \'@INPUT@\'\n  list:      HOTM -> Regions -> Block\n  parameter: Material\n  problem:   no material named \'Stel\' in "Materials" \\(did you mean \'Steel\'\\?\\)\n  allowed:   one of \'Steel\'', sub('value="Steel"', 'value="Stel"')),
    "region_not_mapped": (2, 'hotm: input error in \'@INPUT@\'\n  list:      HOTM -> Regions\n  parameter: Block\n  problem:   the mesh has a region \'Block\' that "Regions" does not map to a material\n  allowed:   a sublist per mesh region: \'Block\'', sub('<ParameterList name="Block"><Parameter name="Material" type="string" value="Steel"/></ParameterList>',
                          '<ParameterList name="Other"><Parameter name="Material" type="string" value="Steel"/></ParameterList>')),
    "box_upper_below_lower": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Geometry -> Block\n  parameter: Upper Corner\n  problem:   entry 1 \\(-0\\.000100\\) is not larger than the same entry of Lower Corner \\(0\\.000000\\)\n  allowed:   Upper Corner > Lower Corner in x, y and z \\(m\\)", sub('value="{1e-4, 1e-4, 1e-4}"', 'value="{1e-4, -1e-4, 1e-4}"')),
    "box_corner_two_entries": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Geometry -> Block\n  parameter: Lower Corner\n  problem:   has 2 entries\n  allowed:   a value of type Array\\(double\\), with at least 3 entries \\(m\\)", sub('value="{0, 0, 0}"', 'value="{0, 0}"')),
    "element_size_too_small": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Geometry -> Block\n  parameter: Element Size\n  problem:   element size 1e-09 m would create about 6e\\+15 tetrahedra for a body of volume 1e-12 m\\^3 \\(limit 5e\\+06\\)\n  allowed:   an element size of at least 1\\.06266e-06 m for this body; for larger meshes generate a mesh file with gmsh and use Type 'Gmsh File'", sub('value="5e-5"', 'value="1e-9"')),
    "motion_two_components": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Prescribed Motion\n  parameter: Velocity\n  problem:   has 2 entries\n  allowed:   a value of type Array\\(double\\), with at least 3 entries \\(m/s\\)", sub('<ParameterList name="Output">', '<ParameterList name="Prescribed Motion"><Parameter name="Velocity" type="Array(double)" value="{1, 2}"/></ParameterList>\n  <ParameterList name="Output">')),
    "missing_mesh_file": (3, "hotm: mesh error in '@INPUT@'\n  list:      HOTM -> Geometry -> Block\n  parameter: File Name\n  problem:   mesh file '@DIR@/no_such_mesh\\.msh' does not exist \\('no_such_mesh\\.msh' resolved against the input file's directory\\)\n  allowed:   the path of a Gmsh MSH 4\\.1 file, absolute or relative to the directory of the XML input file", gmsh("no_such_mesh.msh")),
    "mesh_not_gmsh": (3, "hotm: mesh error in '@DATA@/mesh/bad/not_a_mesh\\.msh'\n  problem:   not a Gmsh mesh file: it does not begin with \\$MeshFormat \\(it begins with 'solid'\\)\n  allowed:   a Gmsh MSH 4\\.1 mesh file \\(ASCII or binary\\), e\\.g\\. written by gmsh -3 model\\.geo -format msh41", gmsh("../data/mesh/bad/not_a_mesh.msh")),
    "mesh_version_22": (3, "hotm: mesh error in '@DATA@/mesh/bad/msh22\\.msh'\n  problem:   unsupported MSH format version 2\\.2; HOTM reads MSH version 4\\.1 only\n  allowed:   re-save the mesh in MSH 4\\.1 format: gmsh @DATA@/mesh/bad/msh22\\.msh -save -format msh41 -o mesh41\\.msh \\(add -bin for binary\\)", gmsh("../data/mesh/bad/msh22.msh")),
    "mesh_truncated": (3, "hotm: mesh error in '@DATA@/mesh/bad/truncated_nodes\\.msh'\n  problem:   the file ends in the \\$Nodes section \\(line 22\\) where a node coordinate was expected: the file is truncated\n  allowed:   re-create the mesh with Gmsh: gmsh -3 model\\.geo -format msh41 -o mesh\\.msh", gmsh("../data/mesh/bad/truncated_nodes.msh")),
    "mesh_truncated_binary": (3, "hotm: mesh error in '@DATA@/mesh/bad/truncated_binary\\.msh'\n  problem:   an element block in the \\$Elements section \\(byte offset 16132\\) announces 84 entries of 32 bytes, but only 1955 bytes follow: the file is truncated or corrupt\n  allowed:   re-create the mesh with Gmsh: gmsh -3 model\\.geo -format msh41 -o mesh\\.msh", gmsh("../data/mesh/bad/truncated_binary.msh")),
    "mesh_undefined_node": (3, "hotm: mesh error in '@DATA@/mesh/bad/undefined_node\\.msh'\n  problem:   element 2 \\(a tetrahedron\\) references node 42, which is not defined in \\$Nodes\n  allowed:   every node of an element must be listed in \\$Nodes; re-create the mesh with Gmsh: gmsh -3 model\\.geo -format msh41 -o mesh\\.msh", gmsh("../data/mesh/bad/undefined_node.msh")),
    "mesh_nan_coordinate": (3, "hotm: mesh error in '@DATA@/mesh/bad/nan_coordinate\\.msh'\n  problem:   1 of 5 nodes have a non-finite coordinate \\(NaN or infinity\\); the first is node 2 \\(Gmsh node 3\\) at \\(0, nan, 0\\)\n  allowed:   finite node coordinates", gmsh("../data/mesh/bad/nan_coordinate.msh")),
    "mesh_inverted_tet": (3, "hotm: mesh error in '@DATA@/mesh/bad/inverted_tet\\.msh'\n  problem:   1 of 2 tetrahedra are inverted \\(negative signed volume det\\[x1-x0, x2-x0, x3-x0\\]/6\\); the first is tet 1 \\(Gmsh element 2\\) with nodes 2 1 3 4 and volume -0\\.333333 m\\^3\n  allowed:   positively oriented tetrahedra \\(Gmsh's convention\\); HOTM does not reorder nodes silently: fix the exporter's node order or re-mesh with Gmsh", gmsh("../data/mesh/bad/inverted_tet.msh")),
    "mesh_degenerate_tet": (3, "hotm: mesh error in '@DATA@/mesh/bad/degenerate_tet\\.msh'\n  problem:   1 of 2 tetrahedra are degenerate \\(flat: \\|volume\\| < 1e-10 L\\^3, L the longest edge\\); the first is tet 1 \\(Gmsh element 2\\) with nodes 1 2 3 4, volume 0 m\\^3 and longest edge 1\\.41421 m\n  allowed:   no flat or collapsed tetrahedra: re-mesh \\(Gmsh's Mesh\\.Optimize removes slivers\\) or merge duplicate nodes", gmsh("../data/mesh/bad/degenerate_tet.msh")),
    "mesh_no_tets": (3, "hotm: mesh error in '@DATA@/mesh/bad/triangles_only\\.msh'\n  problem:   the file contains no tetrahedra \\(2 points, lines or surface elements only\\): it is not a volume mesh\n  allowed:   a 3D mesh: gmsh -3 model\\.geo -format msh41 -o mesh\\.msh \\(a \\.geo with physical groups must put the volumes in a Physical Volume too, or set Mesh\\.SaveAll = 1, else Gmsh saves no tetrahedra\\)", gmsh("../data/mesh/bad/triangles_only.msh")),
    "missing_plugin_library": (4, "hotm: plugin error in '@INPUT@'\n  list:      HOTM -> Plugins\n  parameter: Libraries\n  problem:   plugin library '@DIR@/no_such_plugin\\.so' does not exist\n  allowed:   a path to a shared library \\(\\.so\\) built against HOTM, absolute or relative to the input file", sub('<ParameterList name="Geometry">', '<ParameterList name="Plugins"><Parameter name="Libraries" type="Array(string)" value="{./no_such_plugin.so}"/></ParameterList>\n  <ParameterList name="Geometry">')),
    "plugin_not_a_library": (4, "hotm: plugin error in '@INPUT@'\n  list:      HOTM -> Plugins\n  parameter: Libraries\n  problem:   cannot load plugin library: @DIR@/make_corpus\\.py: invalid ELF header\n  allowed:   a shared library built against this HOTM version \\(find_package\\(HOTM\\)\\); check the path and that its dependencies are found \\(ldd\\)", sub('<ParameterList name="Geometry">', '<ParameterList name="Plugins"><Parameter name="Libraries" type="Array(string)" value="{./make_corpus.py}"/></ParameterList>\n  <ParameterList name="Geometry">')),
    "plugin_registers_nothing": (4, "hotm: plugin error in '@INPUT@'\n  list:      HOTM -> Plugins\n  parameter: Libraries\n  problem:   plugin library 'libz\\.so\\.1' loaded but registered no module\n  allowed:   a library whose sources use HOTM_REGISTER\\(\\.\\.\\.\\) \\(docs/writing_a_plugin\\.md\\)", sub('<ParameterList name="Geometry">', '<ParameterList name="Plugins"><Parameter name="Libraries" type="Array(string)" value="{libz.so.1}"/></ParameterList>\n  <ParameterList name="Geometry">')),
    "unknown_belos_solver": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Thermal Solver -> Linear Solver\n  problem:   'Solver Type' 'Conjugate Gradnt' is not a Belos solver; Belos knows .+", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><ParameterList name="Linear Solver"><Parameter name="Solver Type" type="string" value="Conjugate Gradnt"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "cg_with_nonsymmetric_jacobian": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Thermal Solver \\-> Linear Solver\n  problem:   'Solver Type' 'CG' needs a symmetric Jacobian, and this one is not \\('Integration Correction' 'Variationally Consistent' and 'Conductivity Derivative' true\\); use 'GMRES' \\(or 'Automatic'\\), or turn those off", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><ParameterList name="Linear Solver"><Parameter name="Solver Type" type="string" value="CG"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "pseudoblock_cg_with_nonsymmetric_jacobian": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Thermal Solver \\-> Linear Solver\n  problem:   'Solver Type' 'Pseudo Block cg' needs a symmetric Jacobian, and this one is not \\('Integration Correction' 'Variationally Consistent' and 'Conductivity Derivative' true\\); use 'GMRES' \\(or 'Automatic'\\), or turn those off", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><ParameterList name="Linear Solver"><Parameter name="Solver Type" type="string" value="Pseudo Block cg"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "solver_parameter_misspelt": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Thermal Solver -> Linear Solver\n  problem:   'Solver Parameters' has 'Convergence Tolerence' \\(did you mean 'Convergence Tolerance'\\?\\), which the Belos solver \\(CG or GMRES, 'Solver Type' 'Automatic'\\) does not know; it knows .+", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><ParameterList name="Linear Solver"><ParameterList name="Solver Parameters"><Parameter name="Convergence Tolerence" type="double" value="1e-8"/></ParameterList></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "preconditioner_parameter_misspelt": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Thermal Solver -> Linear Solver\n  problem:   'Preconditioner Parameters' were rejected by the Ifpack2 preconditioner 'RELAXATION' \\(for 'relaxation: sweps', did you mean 'relaxation: sweeps'\\?\\): .+", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><Parameter name="Integration Correction" type="string" value="None"/><ParameterList name="Linear Solver"><Parameter name="Preconditioner Type" type="string" value="RELAXATION"/><ParameterList name="Preconditioner Parameters"><Parameter name="relaxation: sweps" type="int" value="2"/></ParameterList></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "preconditioner_parameters_matrix_free": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Thermal Solver -> Linear Solver\n  problem:   'Preconditioner Parameters' is given, but the matrix-free operator's preconditioner \\(Jacobi, 'Preconditioner Type' 'DIAGONAL'\\) takes none; remove the list, or use 'Operator' 'Assembled' with an Ifpack2 preconditioner", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><ParameterList name="Linear Solver"><ParameterList name="Preconditioner Parameters"><Parameter name="relaxation: sweeps" type="int" value="2"/></ParameterList></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "prescribed_temperature_box_misses": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Heat Fluxes -> Top\n  parameter: Box Lower / Box Upper / Normal Direction\n  problem:   selects no surface node: the bodies' surface spans x \\[0, 0\\.0001\\], y \\[0, 0\\.0001\\], z \\[0, 0\\.0001\\] m, the box is \\[0, 0\\.1\\] x \\[0, 0\\.1\\] x \\[0\\.1, 0\\.1\\] m\n  allowed:   a box \\(in m\\) and normals that some surface node meets", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Top"><Parameter name="Type" type="string" value="Prescribed Temperature"/><Parameter name="Temperature" type="double" value="500"/><Parameter name="Box Lower" type="Array(double)" value="{0, 0, 0.1}"/><Parameter name="Box Upper" type="Array(double)" value="{0.1, 0.1, 0.1}"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "prescribed_flux_normals_miss": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Heat Fluxes -> Side\n  parameter: Box Lower / Box Upper / Normal Direction\n  problem:   selects no surface node: the bodies' surface spans x \\[0, 0\\.0001\\], y \\[0, 0\\.0001\\], z \\[0, 0\\.0001\\] m, the box is \\[0, inf\\] x \\[0, inf\\] x \\[0\\.0001, inf\\] m\n  allowed:   a box \\(in m\\) and normals that some surface node meets", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Side"><Parameter name="Type" type="string" value="Prescribed Flux"/><Parameter name="Flux" type="double" value="1e6"/><Parameter name="Box Lower" type="Array(double)" value="{0, 0, 1e-4}"/><Parameter name="Normal Direction" type="Array(double)" value="{1, 0, 0}"/><Parameter name="Normal Max Angle" type="double" value="10"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "convection_box_misses": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Heat Fluxes -> Cooling\n  parameter: Box Lower / Box Upper / Normal Direction\n  problem:   selects no surface node: the bodies' surface spans x \\[0, 0\\.0001\\], y \\[0, 0\\.0001\\], z \\[0, 0\\.0001\\] m, the box is \\[0, inf\\] x \\[0, inf\\] x \\[0\\.001, inf\\] m\n  allowed:   a box \\(in m\\) and normals that some surface node meets", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Cooling"><Parameter name="Type" type="string" value="Convection"/><Parameter name="Heat Transfer Coefficient" type="double" value="10"/><Parameter name="Ambient Temperature" type="double" value="300"/><Parameter name="Box Lower" type="Array(double)" value="{0, 0, 1e-3}"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "radiation_normals_miss": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Heat Fluxes -> Glow\n  parameter: Box Lower / Box Upper / Normal Direction\n  problem:   selects no surface node: the bodies' surface spans x \\[0, 0\\.0001\\], y \\[0, 0\\.0001\\], z \\[0, 0\\.0001\\] m, the box is \\[-inf, 1\\] x \\[-inf, 1\\] x \\[-inf, 5e-05\\] m\n  allowed:   a box \\(in m\\) and normals that some surface node meets", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Glow"><Parameter name="Type" type="string" value="Radiation"/><Parameter name="Emissivity" type="double" value="0.5"/><Parameter name="Ambient Temperature" type="double" value="300"/><Parameter name="Box Upper" type="Array(double)" value="{1, 1, 5e-5}"/><Parameter name="Normal Direction" type="Array(double)" value="{0, 0, 1}"/><Parameter name="Normal Max Angle" type="double" value="10"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "node_set_misspelt": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Heat Fluxes -> Held\n  parameter: Node Set\n  problem:   the mesh has no node set 'Botom' \\(did you mean 'Bottom'\\?\\)\n  allowed:   one of the mesh's node sets: 'Bottom', 'Ends', 'Lid', 'physical_31'", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Held"><Parameter name="Type" type="string" value="Prescribed Temperature"/><Parameter name="Temperature" type="double" value="300"/><Parameter name="Node Set" type="string" value="Botom"/></ParameterList></ParameterList>\n  <ParameterList name="Time">', gmsh("../data/mesh/faces.msh"))),
    "node_set_on_generated_mesh": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Heat Fluxes -> Cooling\n  parameter: Node Set\n  problem:   'Bottom': the mesh has no node sets\n  allowed:   the name of a physical surface of a Gmsh mesh file \\(generated geometries have none\\): select by Box Lower / Box Upper and Normal Direction instead", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Cooling"><Parameter name="Type" type="string" value="Convection"/><Parameter name="Heat Transfer Coefficient" type="double" value="10"/><Parameter name="Ambient Temperature" type="double" value="300"/><Parameter name="Node Set" type="string" value="Bottom"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "node_set_with_projected_area": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Heat Fluxes \\-> Heated\n  parameter: Projected Area\n  problem:   'Projected Area' cannot be combined with 'Node Set': a node set already gives each node its area on the set's faces\n  allowed:   a value of type bool", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Heated"><Parameter name="Type" type="string" value="Prescribed Flux"/><Parameter name="Flux" type="double" value="1e6"/><Parameter name="Node Set" type="string" value="Lid"/><Parameter name="Normal Direction" type="Array(double)" value="{0, 0, 1}"/><Parameter name="Projected Area" type="bool" value="true"/></ParameterList></ParameterList>\n  <ParameterList name="Time">', gmsh("../data/mesh/faces.msh"))),
    "schwarz_parameter_misspelt": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Thermal Solver -> Linear Solver\n  problem:   'Preconditioner Parameters' has 'schwarz: overlap levl', which the Ifpack2 preconditioner 'SCHWARZ' does not know \\(did you mean 'schwarz: overlap level'\\?\\); Ifpack2's documentation lists its parameters", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><Parameter name="Integration Correction" type="string" value="None"/><ParameterList name="Linear Solver"><Parameter name="Preconditioner Type" type="string" value="SCHWARZ"/><ParameterList name="Preconditioner Parameters"><Parameter name="schwarz: overlap levl" type="int" value="1"/></ParameterList></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "riluk_parameter_misspelt": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Thermal Solver -> Linear Solver\n  problem:   'Preconditioner Parameters' has 'fact: iluk levl', which the Ifpack2 preconditioner 'RILUK' does not read \\(a misspelt name\\?\\); Ifpack2's documentation lists its parameters", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><Parameter name="Integration Correction" type="string" value="None"/><ParameterList name="Linear Solver"><Parameter name="Preconditioner Type" type="string" value="RILUK"/><ParameterList name="Preconditioner Parameters"><Parameter name="fact: iluk levl" type="int" value="1"/></ParameterList></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "correction_with_assembled_operator": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Thermal Solver -> Linear Solver\n  problem:   'Integration Correction' 'Variationally Consistent' needs 'Operator' 'Matrix-Free' \\(the assembled Jacobian is symmetric only\\); set 'Integration Correction' to 'None' to use the Ifpack2 preconditioner 'RILUK'", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><Parameter name="Integration Correction" type="string" value="Variationally Consistent"/><ParameterList name="Linear Solver"><Parameter name="Preconditioner Type" type="string" value="RILUK"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "unknown_preconditioner": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Thermal Solver -> Linear Solver\n  parameter: Preconditioner Type\n  problem:   value 'ILU' is not allowed \\(did you mean 'ILUT'\\?\\)\n  allowed:   a value of type string, one of 'RELAXATION', 'RILUK', 'ILUT', 'CHEBYSHEV', 'DIAGONAL', 'SCHWARZ'", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"><ParameterList name="Linear Solver"><Parameter name="Preconditioner Type" type="string" value="ILU"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "scan_path_zero_speed": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Heat Fluxes -> Laser\n  parameter: Path Speeds\n  problem:   entry 0 = 0 is out of range\n  allowed:   a value of type Array\\(double\\) > 0 \\(m/s\\)", sub('<ParameterList name="Time">', '<ParameterList name="Heat Fluxes"><ParameterList name="Laser"><Parameter name="Type" type="string" value="Gaussian Laser"/><Parameter name="Power" type="double" value="100"/><Parameter name="Absorptivity" type="double" value="0.3"/><Parameter name="Beam Radius" type="double" value="5e-5"/><Parameter name="Path Points" type="Array(double)" value="{0, 0, 1e-4, 1e-4, 0, 1e-4}"/><Parameter name="Path Speeds" type="Array(double)" value="{0}"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "negative_conductivity": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Materials -> Steel\n  parameter: Thermal Conductivity\n  problem:   value -20 is out of range\n  allowed:   a value of type double > 0 \\(W/\\(m K\\)\\)", sub('value="20"', 'value="-20"')),
    "table_not_increasing": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Materials \\-> Steel\n  parameter: Specific Heat Temperatures\n  problem:   'Specific Heat Temperatures' / 'Specific Heat Values': temperatures must be strictly increasing, but entry 2 \\(T = 600 K\\) is not greater than entry 1 \\(T = 900 K\\)\n  allowed:   a value of type Array\\(double\\) > 0, with at least 1 entries \\(K\\)", sub('<Parameter name="Type" type="string" value="Constant Properties"/>\n      <Parameter name="Density" type="double" value="8000"/>\n      <Parameter name="Specific Heat" type="double" value="500"/>',
        '<Parameter name="Type" type="string" value="Temperature Dependent"/>\n      <Parameter name="Density" type="double" value="8000"/>\n      <Parameter name="Specific Heat Temperatures" type="Array(double)" value="{300, 900, 600}"/><Parameter name="Specific Heat Values" type="Array(double)" value="{500, 600, 700}"/><Parameter name="Latent Heat" type="double" value="2e5"/><Parameter name="Melting Temperature" type="double" value="1700"/><Parameter name="Melting Smoothing Width" type="double" value="10"/>')),
    "adaptive_steps_out_of_order": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Time\n  parameter: Minimum Time Step\n  problem:   Minimum Time Step 1\\.000e-06 s, Time Step 1\\.000e-07 s and Maximum Time Step 1\\.000e-07 s are not in order\n  allowed:   Minimum Time Step <= Time Step <= Maximum Time Step", sub('<Parameter name="Time Step" type="double" value="1e-7"/>', '<Parameter name="Time Step" type="double" value="1e-7"/><Parameter name="Adaptive" type="bool" value="true"/><Parameter name="Minimum Time Step" type="double" value="1e-6"/></ParameterList>\n  <ParameterList name="Thermal Solver">')),
    "heat_flux_without_thermal_solver": (2, 'hotm: input error in \'@INPUT@\'\n  list:      HOTM -> Heat Fluxes -> Top\n  parameter: Type\n  problem:   a thermal load is given but there is no "Thermal Solver" list, so no temperature is computed\n  allowed:   add <ParameterList name="Thermal Solver"/> \\(defaults\\) or remove the "Heat Fluxes" list', sub('<ParameterList name="Time">', '<ParameterList name="Heat Fluxes"><ParameterList name="Top"><Parameter name="Type" type="string" value="Uniform Flux"/><Parameter name="Flux" type="double" value="1e6"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "melt_pool_without_thermal_solver": (2, 'hotm: input error in \'@INPUT@\'\n  list:      HOTM -> Melt Pool\n  problem:   melt-pool metrics are asked for but there is no "Thermal Solver" list, so no temperature is computed\n  allowed:   add <ParameterList name="Thermal Solver"/> or remove "Melt Pool"', sub('<ParameterList name="Time">', '<ParameterList name="Melt Pool"><Parameter name="Substrate Regions" type="Array(string)" value="{Block}"/></ParameterList>\n  <ParameterList name="Time">')),
    "melt_pool_unknown_substrate_region": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Melt Pool\n  parameter: Substrate Regions\n  problem:   no region named 'Blok' in the mesh \\(did you mean 'Block'\\?\\)\n  allowed:   names of mesh regions: 'Block'", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Melt Pool"><Parameter name="Substrate Regions" type="Array(string)" value="{Blok}"/></ParameterList>\n  <ParameterList name="Time">')),
    "material_file_missing": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Materials -> Steel\n  parameter: File\n  problem:   '@DIR@/no_such_material\\.xml' cannot be read: cannot open the file \\(it does not exist or is not readable\\)\n  allowed:   the path of a material XML file, absolute or relative to the input file's directory", sub('<Parameter name="Type" type="string" value="Constant Properties"/>\n      <Parameter name="Density" type="double" value="8000"/>\n      <Parameter name="Specific Heat" type="double" value="500"/>\n      <Parameter name="Thermal Conductivity" type="double" value="20"/>', '<Parameter name="File" type="string" value="no_such_material.xml"/>')),
    "material_file_with_parameters": (2, 'hotm: input error in \'@INPUT@\'\n  list:      HOTM -> Materials -> Steel\n  parameter: File\n  problem:   is given together with other parameters\n  allowed:   either "File" alone \\(the material\'s parameters are read from it\\) or the parameters themselves', sub('<Parameter name="Type" type="string" value="Constant Properties"/>', '<Parameter name="File" type="string" value="../../xml_inputs/materials/Al6061.xml"/><Parameter name="Type" type="string" value="Constant Properties"/>')),
    "probes_without_points": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM -> Output -> p\n  problem:   the Output 'Probes' rejected its parameters: no probes: give 'Points' or a line \\('Line Start', 'Line End', 'Line Points'\\)", sub('<Parameter name="Run Directory" type="string" value="should_not_exist"/>', '<Parameter name="Run Directory" type="string" value="should_not_exist"/><ParameterList name="p"><Parameter name="Type" type="string" value="Probes"/></ParameterList>')),
    "stationary_path_two_points": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Heat Fluxes \\-> Laser\n  parameter: Path Points\n  problem:   'Path Points' has 6 entries: a Stationary path takes exactly one point \\{x, y, z\\}\n  allowed:   a value of type Array\\(double\\) \\(m\\)", sub('<ParameterList name="Time">', '<ParameterList name="Thermal Solver"/><ParameterList name="Heat Fluxes"><ParameterList name="Laser"><Parameter name="Type" type="string" value="Gaussian Laser"/><Parameter name="Power" type="double" value="100"/><Parameter name="Absorptivity" type="double" value="0.3"/><Parameter name="Beam Radius" type="double" value="5e-5"/><Parameter name="Path Type" type="string" value="Stationary"/><Parameter name="Path Points" type="Array(double)" value="{0, 0, 1e-4, 1e-4, 0, 1e-4}"/><Parameter name="Dwell Time" type="double" value="1e-3"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')),
    "run_directory_parent_is_file": (5, "hotm: output error in '@INPUT@'\n  list:      HOTM -> Output\n  parameter: Run Directory\n  problem:   cannot create '@WORK@/make_corpus\\.py/should_not_exist': '@WORK@/make_corpus\\.py' is not a directory\n  allowed:   a path whose parent is a writable directory", sub('value="should_not_exist"', 'value="make_corpus.py/should_not_exist"')),
    "run_directory_not_writable": (5, "hotm: output error in '@INPUT@'\n  list:      HOTM -> Output\n  parameter: Run Directory\n  problem:   cannot create '/proc/hotm_should_not_exist': directory '/proc' is not writable\n  allowed:   a path inside a directory you can write to", sub('value="should_not_exist"', 'value="/proc/hotm_should_not_exist"')),
    "run_directory_exists": (5, 'hotm: output error in \'@INPUT@\'\n  list:      HOTM -> Output\n  parameter: Run Directory\n  problem:   the run directory \'@WORK@/existing_run\' already exists\n  allowed:   a new directory, or set <Parameter name="Overwrite" type="bool" value="true"/> in "Output" to replace a previous HOTM run', sub('value="should_not_exist"', 'value="existing_run"')),
    "run_directory_not_hotm": (5, 'hotm: output error in \'@INPUT@\'\n  list:      HOTM -> Output\n  parameter: Run Directory\n  problem:   \'@WORK@/existing_run\' exists but was not made by HOTM \\(no \\.hotm_run marker\\): refusing to delete it even with "Overwrite" = true\n  allowed:   a new directory, or a previous HOTM run directory', sub('<Parameter name="Run Directory" type="string" value="should_not_exist"/>',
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
    "mech_negative_bulk_modulus": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Stress Models \\-> Elastic\n  parameter: Bulk Modulus\n  problem:   value \\-160000000000 is out of range\n  allowed:   a value of type double > 0 \\(Pa\\)", mech(model='<Parameter name="Type" type="string" value="Thermo Elastic"/><Parameter name="Bulk Modulus" type="double" value="-1.6e11"/><Parameter name="Poisson\'s Ratio" type="double" value="0.3"/>')),
    "mech_zero_bulk_modulus": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Stress Models \\-> Elastic\n  parameter: Bulk Modulus\n  problem:   value 0 is out of range\n  allowed:   a value of type double > 0 \\(Pa\\)", mech(model='<Parameter name="Type" type="string" value="Thermo Elastic"/><Parameter name="Bulk Modulus" type="double" value="0"/><Parameter name="Poisson\'s Ratio" type="double" value="0.3"/>')),
    "mech_poisson_above_half": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Stress Models \\-> Elastic\n  parameter: Poisson's Ratio\n  problem:   value 0\\.5 is out of range\n  allowed:   a value of type double in \\(\\-1, 0\\.5\\)", mech(model='<Parameter name="Type" type="string" value="Thermo Elastic"/><Parameter name="Bulk Modulus" type="double" value="1.6e11"/><Parameter name="Poisson\'s Ratio" type="double" value="0.5"/>')),
    "mech_poisson_below_minus_one": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Stress Models \\-> Elastic\n  parameter: Poisson's Ratio\n  problem:   value \\-1 is out of range\n  allowed:   a value of type double in \\(\\-1, 0\\.5\\)", mech(model='<Parameter name="Type" type="string" value="Thermo Elastic"/><Parameter name="Bulk Modulus" type="double" value="1.6e11"/><Parameter name="Poisson\'s Ratio" type="double" value="-1"/>')),
    "mech_negative_yield_stress": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Stress Models \\-> Elastic\n  parameter: Yield Stress\n  problem:   value \\-100000000 is out of range\n  allowed:   a value of type double >= 0 \\(Pa\\)", mech(model=J2.format("-1e8"))),
    "mech_fixed_step_above_cfl": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Mechanics\n  parameter: Fixed Time Step\n  problem:   1\\.000e\\-06 s is above the stable \\(CFL\\) step 6\\.731e\\-09 s of the initial state \\(material point 72\\)\n  allowed:   at most 6\\.731e\\-09 s, or no Fixed Time Step \\(the stable step times CFL Safety Factor\\)", mech(mechanics='<Parameter name="Fixed Time Step" type="double" value="1e-6"/>')),
    "mech_region_without_stress_model": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Regions \\-> Block\n  parameter: Stress Model\n  problem:   missing: \"Mechanics\" is on, so every region needs a stress model\n  allowed:   one of 'Elastic'", mech(region='')),
    "mech_region_unknown_stress_model": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Regions \\-> Block\n  parameter: Stress Model\n  problem:   no stress model named 'Elastc' in \"Stress Models\" \\(did you mean 'Elastic'\\?\\)\n  allowed:   one of 'Elastic'", mech(region='<Parameter name="Stress Model" type="string" value="Elastc"/>')),
    "mech_liquid_without_viscosity": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Regions \\-> Block\n  parameter: Stress Model\n  problem:   the region starts at 2000\\.0 K, above the solidus \\(1660\\.0 K\\) of its material, but the stress model 'Elastic' has no liquid viscosity\n  allowed:   a model that carries a liquid \\('Newtonian Liquid' or 'Phase Aware' with a liquid viscosity\\), or an initial temperature below the solidus", mech(temperature='<Parameter name="Initial Temperature" type="double" value="2000"/>').replace('<Parameter name="Type" type="string" value="Constant Properties"/>\n      <Parameter name="Density" type="double" value="8000"/>\n      <Parameter name="Specific Heat" type="double" value="500"/>',
        '<Parameter name="Type" type="string" value="Temperature Dependent"/>\n      <Parameter name="Density" type="double" value="8000"/>\n      <Parameter name="Specific Heat" type="double" value="500"/><Parameter name="Latent Heat" type="double" value="2e5"/><Parameter name="Melting Temperature" type="double" value="1700"/><Parameter name="Melting Smoothing Width" type="double" value="10"/>')),
    "mech_stress_models_without_mechanics": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Stress Models\n  problem:   stress models are given but there is no \"Mechanics\" list, so nothing moves\n  allowed:   add <ParameterList name=\"Mechanics\"/> or remove \"Stress Models\"", mech().replace('<ParameterList name="Mechanics"></ParameterList>\n', '').replace('<Parameter name="Stress Model" type="string" value="Elastic"/>', '')),
    "mech_gravity_two_entries": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Mechanics\n  parameter: Gravity\n  problem:   has 2 entries\n  allowed:   a value of type Array\\(double\\), with at least 3 entries \\(m/s\\^2\\)", mech(mechanics='<Parameter name="Gravity" type="Array(double)" value="{0, -9.81}"/>')),
    "mech_bc_misses": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Mechanics \\-> Boundary Conditions \\-> Base\n  parameter: Box Lower\n  problem:   selects no surface node\n  allowed:   a box \\(m\\) or node set that meets the bodies' surface", mech(mechanics='<ParameterList name="Boundary Conditions"><ParameterList name="Base"><Parameter name="Box Lower" type="Array(double)" value="{0, 0, 1}"/><Parameter name="Box Upper" type="Array(double)" value="{1, 1, 2}"/></ParameterList></ParameterList>')),
    "mech_bc_bad_component": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Mechanics \\-> Boundary Conditions \\-> Base\n  parameter: Components\n  problem:   has 'w', which is not a component\n  allowed:   letters x, y, z, e\\.g\\. 'z' or 'xyz'", mech(mechanics='<ParameterList name="Boundary Conditions"><ParameterList name="Base"><Parameter name="Components" type="string" value="xw"/></ParameterList></ParameterList>')),
})

# Powder Bed geometry and graded Box (branch powdermesh): a particles file with a bad row, a missing particles file,
# a particle below the substrate top, the reserved "Generator" sublist, a refinement growth rate <= 1, a fine size
# above the box's (coarse) Element Size. The particle CSVs are written beside the inputs.
PARTICLE_HEADER = "id,sphere,x_m,y_m,z_m,radius_m,inner_radius_m,qw,qx,qy,qz\n"
PARTICLE_FILES = {"powder_bad_row.csv": PARTICLE_HEADER + "1,0,5e-5,5e-5,1e-5,1e-5,0,1,0,0,0\n2,0,2e-5,2e-5,1e-5,-1e-5,0,1,0,0,0\n",
                  "powder_sunk.csv": PARTICLE_HEADER + "1,0,5e-5,5e-5,1e-5,1e-5,0,1,0,0,0\n2,0,2e-5,2e-5,0,1e-5,0,1,0,0,0\n"}


def powder_bed(csv, extra=''):
    return sub(BOX, '''<ParameterList name="Block">
      <Parameter name="Type" type="string" value="Powder Bed"/>
      <Parameter name="Particles File" type="string" value="''' + csv + '''"/>''' + extra + '''
      <ParameterList name="Substrate">
        <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, -5e-5}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{1e-4, 1e-4, 0}"/>
        <Parameter name="Bottom Element Size" type="double" value="4e-5"/>
      </ParameterList>
    </ParameterList>''')


GEN_FLOOR = ('''<ParameterList name="Generator"><Parameter name="Number of Particles" type="int" value="5"/>
        <Parameter name="Box Lower" type="Array(double)" value="{0, 0, 1e-5}"/><Parameter name="Box Upper" type="Array(double)" value="{1e-4, 1e-4, 2e-4}"/>
        <Parameter name="Material Density" type="double" value="4430"/>
        <ParameterList name="Size Distribution"><Parameter name="Type" type="string" value="Truncated Gaussian"/>
          <Parameter name="Mean Diameter" type="double" value="3e-5"/><Parameter name="Standard Deviation" type="double" value="5e-6"/>
          <Parameter name="Minimum Diameter" type="double" value="1.5e-5"/><Parameter name="Maximum Diameter" type="double" value="4.5e-5"/>
        </ParameterList></ParameterList>''')


def refined_box(fine, growth):
    return sub('<Parameter name="Element Size" type="double" value="5e-5"/>', '<Parameter name="Element Size" type="double" value="5e-5"/>'
               '<ParameterList name="Refinements"><ParameterList name="top"><Parameter name="Target" type="string" value="Face"/>'
               '<Parameter name="Face" type="string" value="z+"/><Parameter name="Fine Size" type="double" value="' + fine + '"/>'
               '<Parameter name="Growth Rate" type="double" value="' + growth + '"/></ParameterList></ParameterList>')


cases.update({
    "powder_bed_bad_row": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Geometry \\-> Block\n  parameter: Particles File\n  problem:   '@DIR@/powder_bad_row\\.csv' line 3, column 6 \\(radius_m\\): radius \\-1e\\-5 m is not positive\n  allowed:   a radius > 0 \\(m\\)", powder_bed("powder_bad_row.csv")),
    "powder_bed_missing_file": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Geometry \\-> Block\n  parameter: Particles File\n  problem:   '@DIR@/no_such_particles\\.csv' cannot be opened \\(it does not exist or is not readable\\)\n  allowed:   a particle CSV file \\(id,sphere,x_m,y_m,z_m,radius_m,inner_radius_m,qw,qx,qy,qz\\)", powder_bed("no_such_particles.csv")),
    "powder_bed_particle_below_substrate": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Geometry \\-> Block\n  parameter: Particles File\n  problem:   '@DIR@/powder_sunk\\.csv': particle 2 \\(sphere 0\\) reaches 1e\\-05 m below the substrate top z = 0 m \\(its centre is at z = 0 m, radius 1e\\-05 m\\)\n  allowed:   particles above the substrate top, sunk in by at most 'Maximum Overlap' = 0\\.05 of their radius", powder_bed("powder_sunk.csv")),
    "powder_bed_file_and_generator": (2, 'hotm: input error in \'@INPUT@\'\n  list:      HOTM \\-> Geometry \\-> Block\n  parameter: Particles File\n  problem:   given together with a "Generator" sublist\n  allowed:   exactly one of \'Particles File\' \\(the path of a particle CSV file\\) and a "Generator" sublist', powder_bed("powder_sunk.csv", '\n      <ParameterList name="Generator"><Parameter name="Particles" type="int" value="10"/></ParameterList>')),
    "powder_bed_generator_floor_not_substrate_top": (2, "hotm:\\ input\\ error\\ in\\ '@INPUT@'\n\\ \\ list:\\ \\ \\ \\ \\ \\ HOTM\\ \\->\\ Geometry\\ \\->\\ Block\\ \\->\\ Generator\n\\ \\ parameter:\\ Box\\ Lower\n\\ \\ problem:\\ \\ \\ its\\ z\\ \\(1e\\-05\\ m\\),\\ the\\ floor\\ the\\ particles\\ settle\\ on,\\ is\\ not\\ the\\ substrate's\\ top\\ \\(Upper\\ Corner\\ z\\ =\\ 0\\ m\\)\n\\ \\ allowed:\\ \\ \\ Box\\ Lower\\ z\\ equal\\ to\\ the\\ Substrate's\\ Upper\\ Corner\\ z", sub('<Parameter name="Particles File" type="string" value="x.csv"/>', GEN_FLOOR, powder_bed("x.csv"))),
    "box_refinement_growth_rate_one": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Geometry \\-> Block \\-> Refinements \\-> top\n  parameter: Growth Rate\n  problem:   value 1 is out of range\n  allowed:   a value of type double > 1", refined_box("1e-5", "1.0")),
    "box_refinement_fine_above_coarse": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Geometry \\-> Block \\-> Refinements \\-> top\n  parameter: Fine Size\n  problem:   fine size 6e\\-05 m is not below the box's Element Size 5e\\-05 m \\(the coarse size far from the refinement\\)\n  allowed:   0 < Fine Size < Element Size \\(m\\)", refined_box("6e-5", "1.3")),
})
_here = os.path.dirname(os.path.abspath(__file__))
for _name, _text in PARTICLE_FILES.items():
    with open(os.path.join(_here, _name), "w") as f:
        f.write(_text)

# --- Issue 19 (robust): run directories, inputs Teuchos lets through, numerical failure, plugins. Messages are
# written as plain text; lit() makes them patterns (regex-escaped, the @PLACES@ kept). A code "6 writes DIR" is
# a run that started: it may write DIR only (run_bad_inputs.py checks DIR's run.log and last good output).
import re


def lit(text):
    """The text as a pattern: regex-escaped, except the @PLACES@ and the wildcards NUM (a number) and ANY."""
    parts = re.split(r"(@[A-Z]+@|\{NUM\}|\{ANY\})", text)
    wild = {"{NUM}": r"[0-9.e+-]+", "{ANY}": r".+"}
    return "".join(p if re.fullmatch(r"@[A-Z]+@", p) else wild.get(p, re.escape(p).replace("\\ ", " ").replace("\\-", "-")) for p in parts)


def msg(kind, lst, param, problem, allowed, where="'@INPUT@'"):
    lines = [f"hotm: {kind} error in {where}"]
    if lst:
        lines.append(f"  list:      {lst}")
    if param:
        lines.append(f"  parameter: {param}")
    lines.append(f"  problem:   {problem}")
    if allowed:
        lines.append(f"  allowed:   {allowed}")
    return "\n".join(lit(line) for line in lines)


RUN = '<Parameter name="Run Directory" type="string" value="should_not_exist"/>'


def rundir(value, overwrite=False, text=BASE):
    extra = '<Parameter name="Overwrite" type="bool" value="true"/>' if overwrite else ''
    return sub(RUN, f'<Parameter name="Run Directory" type="string" value="{value}"/>' + extra, text)


def writer(name, kind="XDMF", extra=""):
    return sub(RUN, RUN + f'<ParameterList name="{name}"><Parameter name="Type" type="string" value="{kind}"/>{extra}</ParameterList>')


CWD = ("is, or contains, the directory hotm runs in (@WORK@): replacing it would delete the files there",
       "a new directory below or beside the current directory, e.g. 'hotm_run'")
EXISTS = ("the run directory '@WORK@/{}' already exists",
          'a new directory, or set <Parameter name="Overwrite" type="bool" value="true"/> in "Output" to replace a previous HOTM run')
NOT_HOTM = ("'@WORK@/existing_run' exists but was not made by HOTM (no .hotm_run marker): refusing to delete it even with \"Overwrite\" = true",
            "a new directory, or a previous HOTM run directory")
BUSY = ("'@WORK@/locked_run': another HOTM run is writing into it (its lock on .hotm_run is held)",
        "a different Run Directory, or wait until that run has ended")
NAME_OK = ("a plain name of letters, digits, '_', '-' and '.' (not starting with '.', at most 64 characters) that is "
           "not 'run', 'input', 'time_history', 'melt_pool_track' or 'checkpoint...' (files HOTM writes itself)")
DUP = "each parameter and sublist once per list"
BIG = "a magnitude of at most 1e+30 (the input is in SI units)"
OUT = ("output", "HOTM -> Output", "Run Directory")


def out_err(problem, allowed):
    return msg(*OUT, problem, allowed)


def name_err(name, problem):
    return msg("input", "HOTM -> Output", name, problem, NAME_OK)


REGION_UNMAPPED = msg("input", "HOTM -> Regions", "Block", "the mesh has a region 'Block' that \"Regions\" does not map to a material",
                      "a sublist per mesh region: 'Block'")
UNMAPPED_TEXT = sub('<ParameterList name="Block"><Parameter name="Material" type="string" value="Steel"/></ParameterList>',
                    '<ParameterList name="Other"><Parameter name="Material" type="string" value="Steel"/></ParameterList>')
BALL = ('<ParameterList name="Ball"><Parameter name="Type" type="string" value="Sphere"/>'
        '<Parameter name="Center" type="Array(double)" value="{CENTER}"/><Parameter name="Radius" type="double" value="3e-5"/>'
        '<Parameter name="Element Size" type="double" value="1.5e-5"/></ParameterList>')
BALL_REGION = '<ParameterList name="Ball"><Parameter name="Material" type="string" value="Steel"/></ParameterList>'


def with_ball(center, text=BASE, geometry_extra=""):
    t = sub('<ParameterList name="Geometry">', '<ParameterList name="Geometry">' + geometry_extra + BALL.replace("CENTER", center), text)
    return sub('<ParameterList name="Regions">', '<ParameterList name="Regions">' + BALL_REGION, t)


def second_box(lower, upper, text=BASE):
    box = ('<ParameterList name="Inner"><Parameter name="Type" type="string" value="Box"/>'
           f'<Parameter name="Lower Corner" type="Array(double)" value="{lower}"/><Parameter name="Upper Corner" type="Array(double)" value="{upper}"/>'
           '<Parameter name="Element Size" type="double" value="5e-5"/></ParameterList>')
    t = sub('<ParameterList name="Geometry">', '<ParameterList name="Geometry">' + box, text)
    return sub('<ParameterList name="Regions">', '<ParameterList name="Regions"><ParameterList name="Inner"><Parameter name="Material" type="string" value="Steel"/></ParameterList>', t)


def overlap_err(problem):
    return msg("input", "HOTM -> Geometry", "Bodies May Overlap", problem,
               "bodies that at most touch, or \"Bodies May Overlap\" = true if the overlap is meant")


TWO_TETS = ('<ParameterList name="A"><Parameter name="Type" type="string" value="Gmsh File"/><Parameter name="File Name" type="string" value="../data/mesh/two_tets.msh"/></ParameterList>'
            '<ParameterList name="B"><Parameter name="Type" type="string" value="Gmsh File"/><Parameter name="File Name" type="string" value="../data/mesh/two_tets.msh"/></ParameterList>')
THERMAL = '<ParameterList name="Thermal Solver"/>'


def evaporation(boiling, adaptive=False, run="nan_run"):
    t = sub('<ParameterList name="Time">', THERMAL + '<ParameterList name="Heat Fluxes"><ParameterList name="Evap">'
            '<Parameter name="Type" type="string" value="Evaporation"/><Parameter name="Latent Heat of Vaporization" type="double" value="6e6"/>'
            '<Parameter name="Molar Mass" type="double" value="0.0559"/>'
            f'<Parameter name="Boiling Temperature" type="double" value="{boiling}"/></ParameterList></ParameterList>\n  <ParameterList name="Time">')
    if adaptive:
        t = sub('<Parameter name="Time Step" type="double" value="1e-7"/>',
                '<Parameter name="Time Step" type="double" value="1e-7"/><Parameter name="Adaptive" type="bool" value="true"/>', t)
    return rundir(run, text=t)


NAN_EVAP = lit("hotm: run stopped at step 1 (t = 0.000e+00 s): the thermal solve failed: the residual at the start of the step is "
               "not a finite number (NaN or infinity) with a sub-step of {NUM} s, and a smaller one would be below Minimum Time "
               "Step = 1.000e-11 s; the heat flux 'Evap' gives a non-finite heat at node {NUM} (T = 293.1 K at the step's start): "
               "check its parameters (last good output kept)")
HATCH = ('<ParameterList name="Heat Fluxes"><ParameterList name="Laser"><Parameter name="Type" type="string" value="Gaussian Laser"/>'
         '<Parameter name="Power" type="double" value="100"/><Parameter name="Beam Radius" type="double" value="5e-5"/>'
         '<Parameter name="Absorptivity" type="double" value="0.5"/><Parameter name="Path Type" type="string" value="Hatching"/>'
         '<Parameter name="Hatch Start" type="Array(double)" value="{0, 0, 1e-4}"/><Parameter name="Hatch Length" type="double" value="1e-4"/>'
         '<Parameter name="Hatch Spacing" type="double" value="1e-5"/><Parameter name="Hatch Count" type="int" value="COUNT"/>'
         '<Parameter name="Hatch Speed" type="double" value="1"/><Parameter name="Hatch Jump Speed" type="double" value="1"/></ParameterList></ParameterList>')
SLIVER_MESH = "meshes/sliver_tet.msh"
SLIVER_MSG = msg("mesh", "HOTM -> Geometry", "Block",
                 "1 of 2 tetrahedra of geometry 'Block' are slivers (radius ratio 3 r_in / R_circ below 0.001); the worst is tet 1 "
                 "with nodes 1 2 3 4, radius ratio 4.4987e-08",
                 "elements of radius ratio at least 0.001 (1 is a regular tetrahedron): re-mesh (Gmsh's Mesh.Optimize / OptimizeNetgen "
                 "remove slivers) or lower \"Minimum Element Quality\"")
DEEP = '<ParameterList name="HOTM">' + '<ParameterList name="a">' * 10000 + '</ParameterList>' * 10001 + "\n"
DEPTH_MSG = msg("input", "", "", "the XML nests more than 32 elements deep", "at most 32 nested <ParameterList> levels")
BOM = "\ufeff"
UNKNOWN_TIME = cases["unknown_parameter"][1]

cases.update({
    # 3. Run directories: spelt with '.', '..', '/', a trailing '/', a symlink; locked by a running HOTM; a previous
    # run beside an input that fails later (it must stay untouched).
    "rundir_dot": (5, out_err("the run directory '.' (@WORK@) " + CWD[0], CWD[1]), rundir(".")),
    "rundir_dot_slash": (5, out_err("the run directory './' (@WORK@) " + CWD[0], CWD[1]), rundir("./")),
    "rundir_dotdot": (5, out_err("the run directory '..' (@PARENT@) " + CWD[0], CWD[1]), rundir("..", True)),
    "rundir_root": (5, out_err("the run directory '/' " + CWD[0], CWD[1]), rundir("/", True)),
    "rundir_previous_dotdot": (5, out_err("the run directory 'previous_run/..' (@WORK@) " + CWD[0], CWD[1]), rundir("previous_run/..", True)),
    "rundir_trailing_slash_exists": (5, out_err(EXISTS[0].format("existing_run"), EXISTS[1]), rundir("existing_run/")),
    "rundir_dot_components_exists": (5, out_err(EXISTS[0].format("existing_run"), EXISTS[1]), rundir("./existing_run/.")),
    "rundir_double_slash_exists": (5, out_err(EXISTS[0].format("previous_run"), EXISTS[1]), rundir("previous_run//")),
    "rundir_trailing_slash_not_hotm": (5, out_err(*NOT_HOTM), rundir("existing_run/", True)),
    "rundir_locked": (5, out_err(*BUSY), rundir("locked_run", True)),
    "rundir_locked_trailing_slash": (5, out_err(*BUSY), rundir("locked_run//", True)),
    "rundir_locked_dot_spelling": (5, out_err(*BUSY), rundir("./previous_run/../locked_run/", True)),
    "rundir_symlink": (5, out_err("'@WORK@/link_run' is a symbolic link", "the path of a directory itself, not of a link to one"),
                       rundir("link_run", True)),
    "rundir_staging_place_taken": (5, out_err("'@WORK@/.blocked_run.hotm_new', where HOTM writes a new run before it replaces 'blocked_run', exists and was not made by HOTM",
                                              "remove or rename '@WORK@/.blocked_run.hotm_new'"), rundir("blocked_run")),
    "rundir_previous_no_overwrite": (5, out_err(EXISTS[0].format("previous_run"), EXISTS[1]), rundir("previous_run")),
    "rundir_previous_then_region_error": (2, REGION_UNMAPPED, rundir("previous_run/", True, UNMAPPED_TEXT)),
    "rundir_previous_then_mesh_error": (3, cases["missing_mesh_file"][1], rundir("previous_run/", True, gmsh("no_such_mesh.msh"))),
    "rundir_previous_then_overlap": (2, overlap_err("the bodies 'Ball' and 'Block' overlap: 22 of 101 tetrahedra of 'Block' "
                                                    "(about 2.24488e-13 m^3) reach into 'Ball'; their common volume would be counted twice (mass, heat capacity)"),
                                     rundir("previous_run", True, with_ball("5e-5, 5e-5, 1e-4"))),
    "rundir_previous_then_sliver": (3, SLIVER_MSG, rundir("previous_run", True, gmsh(SLIVER_MESH))),
    # Output writers' names become file names: plain names only, none of HOTM's own files.
    "output_name_dotdot": (2, name_err("../evil", "the output writer's name has the character '/'; it becomes the name of its files in the run directory"), writer("../evil")),
    "output_name_slash": (2, name_err("sub/fields", "the output writer's name has the character '/'; it becomes the name of its files in the run directory"), writer("sub/fields")),
    "output_name_ampersand": (2, name_err("a&b", "the output writer's name has the character '&'; it becomes the name of its files in the run directory"), writer("a&amp;b")),
    "output_name_less_than": (2, name_err("a<b", "the output writer's name has the character '<'; it becomes the name of its files in the run directory"), writer("a&lt;b")),
    "output_name_quote": (2, name_err('a"b', "the output writer's name has the character '\"'; it becomes the name of its files in the run directory"), writer("a&quot;b")),
    "output_name_space": (2, name_err("my fields", "the output writer's name has the character ' '; it becomes the name of its files in the run directory"), writer("my fields")),
    "output_name_non_ascii": (2, name_err("fi\u00e9ld", "the output writer's name has the character '?'; it becomes the name of its files in the run directory"), writer("fi\u00e9ld")),
    "output_name_hidden": (2, name_err(".fields", "the output writer's name starts with '.'; it becomes the name of its files in the run directory"), writer(".fields")),
    "output_name_run": (2, name_err("run", "the output writer's name 'run' is that of a file HOTM writes itself (run.*)"), writer("run")),
    "output_name_input_upper_case": (2, name_err("Input", "the output writer's name 'Input' is that of a file HOTM writes itself (Input.*)"), writer("Input")),
    "output_name_time_history": (2, name_err("time_history", "the output writer's name 'time_history' is that of a file HOTM writes itself (time_history.*)"),
                                 writer("time_history", "Probes", '<Parameter name="Points" type="Array(double)" value="{5e-5, 5e-5, 5e-5}"/>')),
    "output_name_melt_pool_track": (2, name_err("melt_pool_track", "the output writer's name 'melt_pool_track' is that of a file HOTM writes itself (melt_pool_track.*)"), writer("melt_pool_track")),
    "output_name_checkpoint": (2, name_err("checkpoint_1", "the output writer's name 'checkpoint_1' is that of HOTM's checkpoint files"), writer("checkpoint_1")),
    "output_name_too_long": (2, name_err("f" * 65, "the output writer's name has 65 characters; it becomes the name of its files"), writer("f" * 65)),
    # 4. What Teuchos would let through: a byte-order mark (accepted), nesting, duplicated names, NaN/Inf in
    # arrays, implausible magnitudes and counts, overlapping bodies, slivers.
    "bom_then_unknown_parameter": (2, UNKNOWN_TIME, BOM + cases["unknown_parameter"][2]),
    "bom_then_text": (2, cases["not_xml"][1], BOM + "this is not XML\n"),
    "nesting_10000_deep": (2, DEPTH_MSG, DEEP),
    "nesting_33_deep": (2, DEPTH_MSG, sub("</ParameterList>\n</ParameterList>", "</ParameterList>" + '<ParameterList name="x">' * 32 + "</ParameterList>" * 32 + "\n</ParameterList>")),
    "duplicate_parameter": (2, msg("input", "HOTM -> Materials -> Steel", "Density", "the parameter is given more than once in this list (Teuchos would keep one silently)", DUP),
                            sub('<Parameter name="Density" type="double" value="8000"/>', '<Parameter name="Density" type="double" value="8000"/><Parameter name="Density" type="double" value="7000"/>')),
    "duplicate_parameter_other_type": (2, msg("input", "HOTM -> Time", "Time Step", "the parameter is given more than once in this list (Teuchos would keep one silently)", DUP),
                                       sub('<Parameter name="Time Step" type="double" value="1e-7"/>', '<Parameter name="Time Step" type="double" value="1e-7"/><Parameter name="Time Step" type="string" value="1e-8"/>')),
    "duplicate_top_sublist": (2, msg("input", "HOTM", "Time", "the sublist is given more than once in this list (Teuchos would keep one silently)", DUP),
                              sub('<ParameterList name="Output">', '<ParameterList name="Time"><Parameter name="Final Time" type="double" value="2e-6"/></ParameterList>\n  <ParameterList name="Output">')),
    "duplicate_material": (2, msg("input", "HOTM -> Materials", "Steel", "the sublist is given more than once in this list (Teuchos would keep one silently)", DUP),
                           sub('  </ParameterList>\n  <ParameterList name="Regions">', '  <ParameterList name="Steel"><Parameter name="Type" type="string" value="Constant Properties"/></ParameterList>\n  </ParameterList>\n  <ParameterList name="Regions">')),
    "duplicate_body": (2, msg("input", "HOTM -> Geometry", "Block", "the sublist is given more than once in this list (Teuchos would keep one silently)", DUP),
                       sub('<ParameterList name="Geometry">', '<ParameterList name="Geometry">' + BOX)),
    "duplicate_region": (2, msg("input", "HOTM -> Regions", "Block", "the sublist is given more than once in this list (Teuchos would keep one silently)", DUP),
                         sub('<ParameterList name="Regions">', '<ParameterList name="Regions"><ParameterList name="Block"><Parameter name="Material" type="string" value="Steel"/></ParameterList>')),
    "duplicate_parameter_and_sublist": (2, msg("input", "HOTM", "Output", "the sublist is given more than once in this list (Teuchos would keep one silently)", DUP),
                                        sub('<ParameterList name="Output">', '<Parameter name="Output" type="string" value="x"/>\n  <ParameterList name="Output">')),
    "array_nan": (2, msg("input", "HOTM -> Geometry -> Block", "Lower Corner", "array entry 1 ('nan') is not a finite number", "finite numbers in every entry"),
                  sub('value="{0, 0, 0}"', 'value="{0, nan, 0}"')),
    "array_nan_upper_case": (2, msg("input", "HOTM -> Geometry -> Block", "Lower Corner", "array entry 0 ('NaN') is not a finite number", "finite numbers in every entry"),
                             sub('value="{0, 0, 0}"', 'value="{NaN, 0, 0}"')),
    "array_inf": (2, msg("input", "HOTM -> Geometry -> Block", "Upper Corner", "array entry 1 ('inf') is not a finite number", "finite numbers in every entry"),
                  sub('value="{1e-4, 1e-4, 1e-4}"', 'value="{1e-4, inf, 1e-4}"')),
    "array_minus_infinity": (2, msg("input", "HOTM -> Geometry -> Block", "Upper Corner", "array entry 2 ('-infinity') is not a finite number", "finite numbers in every entry"),
                             sub('value="{1e-4, 1e-4, 1e-4}"', 'value="{1e-4, 1e-4, -infinity}"')),
    "array_nan_probe_point": (2, msg("input", "HOTM -> Output -> p", "Points", "array entry 1 ('nan') is not a finite number", "finite numbers in every entry"),
                              writer("p", "Probes", '<Parameter name="Points" type="Array(double)" value="{5e-5, nan, 5e-5}"/>')),
    "array_nan_velocity": (2, msg("input", "HOTM -> Prescribed Motion", "Velocity", "array entry 2 ('nan') is not a finite number", "finite numbers in every entry"),
                           sub('<ParameterList name="Output">', '<ParameterList name="Prescribed Motion"><Parameter name="Velocity" type="Array(double)" value="{0, 0, nan}"/></ParameterList>\n  <ParameterList name="Output">')),
    "array_huge_entry": (2, msg("input", "HOTM -> Geometry -> Block", "Upper Corner", "array entry 0 = 1e35 is implausibly large for an SI quantity", BIG),
                         sub('value="{1e-4, 1e-4, 1e-4}"', 'value="{1e35, 1e-4, 1e-4}"')),
    "huge_density": (2, msg("input", "HOTM -> Materials -> Steel", "Density", "value 1e300 is implausibly large for an SI quantity", BIG), sub('value="8000"', 'value="1e300"')),
    "huge_conductivity": (2, msg("input", "HOTM -> Materials -> Steel", "Thermal Conductivity", "value 2e40 is implausibly large for an SI quantity", BIG), sub('value="20"', 'value="2e40"')),
    "huge_negative_temperature": (2, msg("input", "HOTM -> Regions -> Block", "Initial Temperature", "value -1e31 is implausibly large for an SI quantity", BIG),
                                  sub('<Parameter name="Material" type="string" value="Steel"/></ParameterList>', '<Parameter name="Material" type="string" value="Steel"/><Parameter name="Initial Temperature" type="double" value="-1e31"/></ParameterList>')),
    "huge_final_time": (2, msg("input", "HOTM -> Time", "Final Time", "value 9e99 is implausibly large for an SI quantity", BIG), sub('value="1e-6"', 'value="9e99"')),
    "hatch_count_huge": (2, msg("input", "HOTM -> Heat Fluxes -> Laser", "Hatch Count", "2000000000 hatches is implausible: "
                                "at most 1000000 hatches are allowed, and these would take 512 GB where this machine has {NUM} GB available",
                                "an int in [1, 1000000] whose hatches fit in the available memory"),
                         sub('<ParameterList name="Time">', THERMAL + HATCH.replace("COUNT", "2000000000") + '\n  <ParameterList name="Time">')),
    "probe_line_points_huge": (2, msg("input", "HOTM -> Output -> p", "Line Points", "2000000000 probes is implausible: "
                                      "at most 1000000 probes are allowed, and these would take 176 GB where this machine has {NUM} GB available",
                                      "an int in [2, 1000000] whose probes fit in the available memory"),
                               writer("p", "Probes", '<Parameter name="Line Start" type="Array(double)" value="{0, 0, 0}"/><Parameter name="Line End" type="Array(double)" value="{1e-4, 0, 0}"/>'
                                      '<Parameter name="Line Points" type="int" value="2000000000"/>')),
    "overlap_particle_in_substrate": (2, overlap_err("the bodies 'Ball' and 'Block' overlap: 22 of 101 tetrahedra of 'Block' (about 2.24488e-13 m^3) reach into 'Ball'; "
                                                     "their common volume would be counted twice (mass, heat capacity)"), with_ball("5e-5, 5e-5, 1e-4")),
    "overlap_same_mesh_twice": (2, overlap_err("the bodies 'A' and 'B' overlap: 2 of 2 tetrahedra of 'B' (about 0.5 m^3) reach into 'A'; "
                                               "their common volume would be counted twice (mass, heat capacity)"),
                                sub('<ParameterList name="Block"><Parameter name="Material" type="string" value="Steel"/></ParameterList>',
                                    '<ParameterList name="Particle"><Parameter name="Material" type="string" value="Steel"/></ParameterList>', sub(BOX, TWO_TETS))),
    "overlap_box_inside_box": (2, overlap_err("the bodies 'Inner' and 'Block' overlap: 50 of 101 tetrahedra of 'Block' (about 5.94663e-13 m^3) reach into 'Inner'; "
                                              "their common volume would be counted twice (mass, heat capacity)"), second_box("{2.5e-5, 2.5e-5, 2.5e-5}", "{7.5e-5, 7.5e-5, 7.5e-5}")),
    "overlap_boxes_partly": (2, overlap_err("the bodies 'Inner' and 'Block' overlap: {NUM} of {NUM} tetrahedra of 'Block' (about {NUM} m^3) reach into 'Inner'; "
                                            "their common volume would be counted twice (mass, heat capacity)"), second_box("{5e-5, 5e-5, 5e-5}", "{1.5e-4, 1.5e-4, 1.5e-4}")),
    "sliver_tetrahedron": (3, SLIVER_MSG, gmsh(SLIVER_MESH)),
    "minimum_quality_above_one": (2, msg("input", "HOTM -> Geometry", "Minimum Element Quality", "value 2 is out of range", "a value of type double in [0, 1]"),
                                  sub('<ParameterList name="Geometry">', '<ParameterList name="Geometry"><Parameter name="Minimum Element Quality" type="double" value="2"/>')),
    "bodies_may_overlap_not_bool": (2, msg("input", "HOTM -> Geometry", "Bodies May Overlap", "value 'yes' is not a bool", "true or false"),
                                    sub('<ParameterList name="Geometry">', '<ParameterList name="Geometry"><Parameter name="Bodies May Overlap" type="bool" value="yes"/>')),
    # The plugin loader reads the interface stamp first: a library without one is not an HOTM plugin.
    "plugin_registers_nothing": (4, msg("plugin", "HOTM -> Plugins", "Libraries", "'{ANY}/libz.so.1{ANY}' is not an HOTM plugin: it carries no HOTM interface stamp (HOTM_REGISTER records one)",
                                        "a library whose sources use HOTM_REGISTER(...) (docs/writing_a_plugin.md)"), cases["plugin_registers_nothing"][2]),
    # 5. Numerical failure in a run that started: exit 6 naming the load and node, the last good output kept.
    "nan_evaporation_boiling_1K": ("6 writes nan_run", NAN_EVAP, evaporation(1)),
    "nan_evaporation_boiling_1K_adaptive": ("6 writes nan_run", NAN_EVAP, evaporation(1, adaptive=True)),
    "nan_evaporation_boiling_1mK": ("6 writes nan_run", NAN_EVAP, evaporation(1e-3)),
})

os.makedirs(os.path.join(os.path.dirname(os.path.abspath(__file__)), "meshes"), exist_ok=True)
os.makedirs(os.path.join(os.path.dirname(os.path.abspath(__file__)), "valid"), exist_ok=True)
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "valid", "base.xml"), "w") as f:
    f.write(BASE)  # valid: the command-line run-directory cases of run_bad_inputs.py use it
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), SLIVER_MESH), "w") as f:
    # A tetrahedron and a flat cap on its slanted face (10 nm high on 100 um edges): not degenerate, a sliver.
    f.write("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"Block\"\n$EndPhysicalNames\n$Entities\n0 0 0 1\n"
            "1 0 0 0 1 1 1 1 1 0\n$EndEntities\n$Nodes\n1 5 1 5\n3 1 0 5\n1\n2\n3\n4\n5\n0 0 0\n1e-4 0 0\n0 1e-4 0\n0 0 1e-4\n"
            "3.3339106e-05 3.3339106e-05 3.3339106e-05\n$EndNodes\n$Elements\n1 2 1 2\n3 1 4 2\n1 1 2 3 4\n2 2 3 4 5\n$EndElements\n")

# Probes and melt-pool measures (issue 20): a probe outside every body, bad symmetry planes.
MELT = '<ParameterList name="Thermal Solver"/><ParameterList name="Melt Pool"><Parameter name="Substrate Regions" type="Array(string)" value="{Block}"/>{}</ParameterList>\n  <ParameterList name="Time">'
cases.update({
    "probe_outside_every_body": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Output \\-> p\n  parameter: Points\n  problem:   probe 1 at \\(5e\\-05, 5e\\-05, 0\\.0002\\) m is outside every body \\(the body ends 0\\.000100113 m before it, on the line to its nearest material point\\)\n  allowed:   points inside or on a body \\(up to 0\\.25 h outside, h the local point spacing, e\\.g\\. a curved surface's facets\\)", sub('<Parameter name="Run Directory" type="string" value="should_not_exist"/>', '<Parameter name="Run Directory" type="string" value="should_not_exist"/><ParameterList name="p"><Parameter name="Type" type="string" value="Probes"/><Parameter name="Points" type="Array(double)" value="{5e-5, 5e-5, 5e-5, 5e-5, 5e-5, 2e-4}"/></ParameterList>')),
    "melt_pool_symmetry_plane_horizontal": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Melt Pool\n  parameter: Symmetry Planes\n  problem:   entry 'z = 0' is not a plane\n  allowed:   'x = <value>' or 'y = <value>' \\(m\\), a vertical plane that contains the scan direction or is perpendicular to it", sub('<ParameterList name="Time">', MELT.replace('{}', '<Parameter name="Symmetry Planes" type="Array(string)" value="{z = 0}"/>'))),
    "melt_pool_symmetry_plane_inside": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Melt Pool\n  parameter: Symmetry Planes\n  problem:   the plane 'y = 5e\\-5' passes through the domain \\(material points on both sides\\)\n  allowed:   planes on a face of the domain, the domain on one side", sub('<ParameterList name="Time">', MELT.replace('{}', '<Parameter name="Symmetry Planes" type="Array(string)" value="{y = 5e-5}"/>'))),
})

# Free surface (issue 17): the Surface Tension traction on a liquid block. TENSION(traction parameters) builds it.
def tension(params):
    liquid = '<Parameter name="Type" type="string" value="Newtonian Liquid"/><Parameter name="Bulk Modulus" type="double" value="1e7"/><Parameter name="Viscosity" type="double" value="0.1"/>'
    return sub('<ParameterList name="Time">', '<ParameterList name="Tractions"><ParameterList name="Tension"><Parameter name="Type" type="string" value="Surface Tension"/>' + params +
               '</ParameterList></ParameterList>\n  <ParameterList name="Time">', mech(model=liquid))

cases.update({
    "surface_tension_negative": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Tractions \\-> Tension\n  parameter: Surface Tension\n  problem:   value \\-1\\.5 is out of range\n  allowed:   a value of type double >= 0 \\(N/m\\)", tension('<Parameter name="Surface Tension" type="double" value="-1.5"/><Parameter name="Curvature Neighbourhood" type="double" value="1e-4"/>')),
    "surface_tension_table_not_increasing": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Tractions \\-> Tension\n  parameter: Surface Tension Temperatures\n  problem:   temperatures must be strictly increasing, but entry 1 \\(T = 1900 K\\) is not greater than entry 0 \\(T = 2000 K\\)\n  allowed:   strictly increasing temperatures \\(K\\), as many as 'Surface Tension Values'", tension('<Parameter name="Surface Tension Temperatures" type="Array(double)" value="{2000, 1900}"/><Parameter name="Surface Tension Values" type="Array(double)" value="{1.5, 1.6}"/><Parameter name="Curvature Neighbourhood" type="double" value="1e-4"/>')),
    "curvature_neighbourhood_below_spacing": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM \\-> Tractions \\-> Tension\n  parameter: Curvature Neighbourhood\n  problem:   1e\\-05 m is smaller than the surface node spacing \\(3\\.604e\\-05 m, the mean distance to the nearest surface node\\)\n  allowed:   at least the node spacing; about twice it \\(7\\.208e\\-05 m\\) is best", tension('<Parameter name="Surface Tension" type="double" value="1.5"/><Parameter name="Curvature Neighbourhood" type="double" value="1e-5"/>')),
})

# --- Contact (issue 17 item 4; docs/contact.md): welded body pairs must name bodies of the mesh, in pairs.
def welded(pairs):
    return sub('<ParameterList name="Time">', '<ParameterList name="Meshfree"><Parameter name="Welded Body Pairs" type="Array(double)" value="'
               + pairs + '"/></ParameterList>\n  <ParameterList name="Time">', second_box("{2e-4, 0, 0}", "{3e-4, 1e-4, 1e-4}"))

cases.update({
    "contact_welded_body_missing": (2, msg("input", "HOTM -> Meshfree", "Welded Body Pairs",
                                           "pair 1 names body 5, but the mesh has 2 bodies (0..1)",
                                           "pairs of two different body ids in 0..1 (the output's body_id)"), welded("{0, 5}")),
    "contact_welded_pairs_odd": (2, msg("input", "HOTM -> Meshfree", "Welded Body Pairs",
                                        "\"Welded Body Pairs\" has 3 entries, not a list of pairs",
                                        "a value of type Array(double)"), welded("{0, 1, 1}")),
})

# --- Issue 19, second part (robust2): overlapping bodies within one geometry source (a Gmsh file with two
# volumes meshed apart: each is a body of its own, and they overlap).
TWO_VOLUMES_MESH = "meshes/two_volumes_overlapping.msh"
TWO_VOLUMES = ("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"Block\"\n$EndPhysicalNames\n$Entities\n0 0 0 2\n"
               "1 0 0 0 1e-4 1e-4 1e-4 1 1 0\n2 5e-6 5e-6 5e-6 1.05e-4 1.05e-4 1.05e-4 1 1 0\n$EndEntities\n"
               "$Nodes\n2 8 1 8\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1e-4 0 0\n0 1e-4 0\n0 0 1e-4\n"
               "3 2 0 4\n5\n6\n7\n8\n5e-6 5e-6 5e-6\n1.05e-4 5e-6 5e-6\n5e-6 1.05e-4 5e-6\n5e-6 5e-6 1.05e-4\n$EndNodes\n"
               "$Elements\n2 2 1 2\n3 1 4 1\n1 1 2 3 4\n3 2 4 1\n2 5 6 7 8\n$EndElements\n")
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), TWO_VOLUMES_MESH), "w") as f:
    f.write(TWO_VOLUMES)
# Found by fuzzing (unit_tests/fuzz, fuzz_scan_path): a scan-path CSV whose segment is too long for its time to be
# a finite number (the beam position was then read past the path's segments).
HUGE_PATH_CSV = "scan_path_huge.csv"
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), HUGE_PATH_CSV), "w") as f:
    f.write("x,y,z,speed,laser_on\n0,0,0,,\n1e200,0,0,1,1\n")
CSV_LASER = (HATCH[:HATCH.index('<Parameter name="Path Type"')] + '<Parameter name="Path Type" type="string" value="CSV File"/>'
             '<Parameter name="Path File" type="string" value="' + HUGE_PATH_CSV + '"/></ParameterList></ParameterList>')
cases.update({
    "overlap_two_volumes_one_file": (2, overlap_err(
        "the geometry 'Block' has overlapping bodies, its body 1 of 2 (region 'Block') and body 2 of 2 (region 'Block'): "
        "1 of 1 tetrahedra of 'body 2' (about 1.66667e-13 m^3) reach into 'body 1'; their common volume would be counted "
        "twice (mass, heat capacity)"), gmsh(TWO_VOLUMES_MESH)),
    "scan_path_csv_time_not_finite": (2, msg("input", "HOTM -> Heat Fluxes -> Laser", "Path File", "'Path File' '@DIR@/" + HUGE_PATH_CSV + "' line 3: "
                                      "the move from the previous waypoint takes a time that is not a finite number (a coordinate or the speed is out of any plausible range)",
                                      "a value of type string, not empty"), sub('<ParameterList name="Time">', THERMAL + CSV_LASER + '\n  <ParameterList name="Time">')),
})

here = os.path.dirname(os.path.abspath(__file__))
for name, (code, msg, text) in cases.items():
    with open(os.path.join(here, name + ".xml"), "w") as f:
        f.write(text)
    with open(os.path.join(here, name + ".expect"), "w") as f:
        f.write(f"{code}\n{msg}\n")  # msg: one regular expression per message line
print(len(cases), "bad inputs written")

# --- Powder-bed generator (hotm-powder; issue 18). Written to powder/, run by unit_tests/powder/run_powder_bad_inputs.py
# through hotm-powder (these inputs are not hotm inputs). Each message is literal text (escaped here) with @INPUT@
# and @DIR@ for the input file and its directory.
import re as _re

POWDER = """<ParameterList name="HOTM Powder">
  <ParameterList name="Generator">
    <Parameter name="Number of Particles" type="int" value="300"/>
    <Parameter name="Box Lower" type="Array(double)" value="{0, 0, 0}"/>
    <Parameter name="Box Upper" type="Array(double)" value="{2e-4, 2e-4, 4e-4}"/>
    <Parameter name="Material Density" type="double" value="4430"/>
    <ParameterList name="Size Distribution">
      <Parameter name="Type" type="string" value="Truncated Gaussian"/>
      <Parameter name="Mean Diameter" type="double" value="3e-5"/>
      <Parameter name="Standard Deviation" type="double" value="5e-6"/>
      <Parameter name="Minimum Diameter" type="double" value="1.5e-5"/>
      <Parameter name="Maximum Diameter" type="double" value="4.5e-5"/>
    </ParameterList>
    <ParameterList name="Compaction">
      <Parameter name="Target Packing Density" type="double" value="0.55"/>
      <Parameter name="Layer Thickness" type="double" value="1e-4"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="should_not_exist"/>
  </ParameterList>
</ParameterList>
"""


def powder(old, new):
    return sub(old, new, POWDER)


def literal(msg):
    """The whole message as a pattern: each line escaped, the placeholders kept."""
    out = []
    for line in msg.split("\n"):
        e = _re.escape(line)
        for key in ("INPUT", "DIR"):
            e = e.replace(_re.escape(f"@{key}@"), f"@{key}@")
        out.append(e)
    return "\n".join(out)


MEASURED = ('<Parameter name="Type" type="string" value="Measured"/><Parameter name="File" type="string" value="not_cumulative_psd.csv"/>')
GAUSS_PARAMS = POWDER[POWDER.index('<Parameter name="Type" type="string" value="Truncated Gaussian"/>'):POWDER.index('    </ParameterList>\n    <ParameterList name="Compaction">')]
powder_cases = {
    "powder_min_diameter_above_max": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM Powder -> Generator -> Size Distribution\n  parameter: Minimum Diameter\n  problem:   Minimum Diameter 5e-05 m is not below Maximum Diameter 4.5e-05 m\n  allowed:   0 < Minimum Diameter < Maximum Diameter (m)",
                                      powder('name="Minimum Diameter" type="double" value="1.5e-5"', 'name="Minimum Diameter" type="double" value="5e-5"')),
    "powder_packing_above_074": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM Powder -> Generator -> Compaction\n  parameter: Target Packing Density\n  problem:   value 0.8 is out of range\n  allowed:   a value of type double in [0, 0.74]",
                                 powder('value="0.55"', 'value="0.8"')),
    "powder_box_too_small": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM Powder -> Generator\n  parameter: Box Upper\n  problem:   box too small for the particles: they would fill 1.118 of it, more than random insertion can place (0.35)\n  allowed:   a box with z extent at least 319.3 um for these particles (m)",
                             powder('value="{2e-4, 2e-4, 4e-4}"', 'value="{2e-4, 2e-4, 1e-4}"')),
    "powder_particle_wider_than_box": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM Powder -> Generator\n  parameter: Box Upper\n  problem:   box too small for the particles: its x extent 40 um is below the largest particle's extent 44.67 um\n  allowed:   a box at least 44.67 um (twice that across periodic sides) in every direction (m)",
                                       powder('value="{2e-4, 2e-4, 4e-4}"', 'value="{4e-5, 2e-3, 4e-3}"')),
    "powder_psd_not_cumulative": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM Powder -> Generator -> Size Distribution\n  parameter: File\n  problem:   '@DIR@/not_cumulative_psd.csv' line 4: cumulative fraction 0.4 is below the previous row's 0.6: the file is not cumulative\n  allowed:   a CSV file of rows 'diameter_m,cumulative_fraction' (a header line allowed), diameters increasing (m), cumulative fractions non-decreasing from 0 to 1 (-)",
                                  powder(GAUSS_PARAMS, MEASURED)),
    "powder_target_unreachable": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM Powder -> Generator -> Compaction\n  parameter: Target Packing Density\n  problem:   unreachable: the particles' volume 4.470845509e-12 m^3 fills only 0.1118 of the layer of 1000 um\n  allowed:   a target below that, a thinner Layer Thickness or more particles",
                                  powder('<Parameter name="Layer Thickness" type="double" value="1e-4"/>', '<Parameter name="Layer Thickness" type="double" value="1e-3"/>').replace('value="{2e-4, 2e-4, 4e-4}"', 'value="{2e-4, 2e-4, 1.5e-3}"')),
    "powder_unknown_parameter": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM Powder -> Generator\n  parameter: Number of Particle\n  problem:   unknown parameter (did you mean 'Number of Particles'?)\n  allowed:   the parameters 'Number of Particles', 'Seed', 'Box Lower', 'Box Upper', 'Sides', 'Material Density', 'Insertion Attempts', 'Size Distribution (sublist)', 'Shapes (sublist)', 'Compaction (sublist)'",
                                 powder('name="Number of Particles"', 'name="Number of Particle"')),
}
# Defective particles (branch powder2): the shape fractions summing above 1, irregular spheres that may not overlap,
# a satellite as large as its host.
def powder_shapes(entries):
    return powder('    <ParameterList name="Compaction">', '    <ParameterList name="Shapes">\n' + entries +
                  '    </ParameterList>\n    <ParameterList name="Compaction">')


powder_cases.update({
    "powder_shape_fractions_above_1": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM Powder -> Generator -> Shapes\n  parameter: Irregular Fraction\n  problem:   Hollow Fraction + Clump Fraction + Satellite Fraction + Irregular Fraction = 1.2 is above 1\n  allowed:   fractions (-) summing to at most 1",
                                       powder_shapes('      <Parameter name="Hollow Fraction" type="double" value="0.3"/>\n      <Parameter name="Satellite Fraction" type="double" value="0.5"/>\n      <Parameter name="Irregular Fraction" type="double" value="0.4"/>\n')),
    "powder_irregular_spheres_apart": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM Powder -> Generator -> Shapes\n  parameter: Irregular Aspect Ratio Maximum\n  problem:   with 2 spheres, aspect ratio 1.9 and radius variation 0.2 the centres of neighbouring spheres can be 1.887 d/2 apart, beyond their smallest radius sum 1.6 d/2\n  allowed:   a smaller aspect ratio or variation, or more Irregular Spheres: sqrt((2 (a_max - 1)/(n - 1))^2 + 8 v^2) < 2 (1 - v)",
                                       powder_shapes('      <Parameter name="Irregular Fraction" type="double" value="0.5"/>\n      <Parameter name="Irregular Spheres" type="int" value="2"/>\n      <Parameter name="Irregular Aspect Ratio Maximum" type="double" value="1.9"/>\n')),
    "powder_satellite_as_large_as_host": (2, "hotm: input error in '@INPUT@'\n  list:      HOTM Powder -> Generator -> Shapes\n  parameter: Satellite Radius Ratio\n  problem:   value 1.2 is out of range\n  allowed:   a value of type double in (0, 1)",
                                          powder_shapes('      <Parameter name="Satellite Fraction" type="double" value="0.5"/>\n      <Parameter name="Satellite Radius Ratio" type="double" value="1.2"/>\n')),
})
powder_dir = os.path.join(here, "powder")
os.makedirs(powder_dir, exist_ok=True)
with open(os.path.join(powder_dir, "not_cumulative_psd.csv"), "w") as f:
    f.write("diameter_m,cumulative_fraction\n1.5e-5,0\n2.5e-5,0.6\n3.5e-5,0.4\n4.5e-5,1\n")
for name, (code, msg, text) in powder_cases.items():
    with open(os.path.join(powder_dir, name + ".xml"), "w") as f:
        f.write(text)
    with open(os.path.join(powder_dir, name + ".expect"), "w") as f:
        f.write(f"{code}\n{literal(msg)}\n")
print(len(powder_cases), "powder bad inputs written to powder/")
