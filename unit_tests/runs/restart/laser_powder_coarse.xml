<!-- The restart tests' thermal run (unit_tests/runs/run_restart.py): a coarse copy of
     xml_inputs/examples/laser_track_on_powder.xml (two particles on a small substrate, coarse elements, BDF2,
     adaptive steps, melt-pool metrics, a probe writer), short enough for CI. MATERIAL_FILE is replaced by the
     absolute path of xml_inputs/materials/Ti-6Al-4V.xml. -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Substrate">
      <Parameter name="Type" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-60e-6, -40e-6, -30e-6}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{60e-6, 40e-6, 0}"/>
      <Parameter name="Element Size" type="double" value="15e-6"/>
    </ParameterList>
    <ParameterList name="Particle 1">
      <Parameter name="Type" type="string" value="Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{-20e-6, 0, 16e-6}"/>
      <Parameter name="Radius" type="double" value="15e-6"/>
      <Parameter name="Element Size" type="double" value="10e-6"/>
    </ParameterList>
    <ParameterList name="Particle 2">
      <Parameter name="Type" type="string" value="Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{20e-6, 5e-6, 15e-6}"/>
      <Parameter name="Radius" type="double" value="14e-6"/>
      <Parameter name="Element Size" type="double" value="10e-6"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="Ti-6Al-4V">
      <Parameter name="File" type="string" value="MATERIAL_FILE"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="Substrate"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Particle 1"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Particle 2"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="Final Time" type="double" value="2.5e-5"/>
    <Parameter name="Time Step" type="double" value="2e-6"/>
    <Parameter name="Adaptive" type="bool" value="true"/>
    <Parameter name="Maximum Temperature Change" type="double" value="500"/>
  </ParameterList>
  <ParameterList name="Thermal Solver">
    <Parameter name="Time Integrator" type="string" value="BDF2"/>
  </ParameterList>
  <ParameterList name="Heat Fluxes">
    <ParameterList name="laser">
      <Parameter name="Type" type="string" value="Gaussian Laser"/>
      <Parameter name="Power" type="double" value="100"/>
      <Parameter name="Absorptivity" type="double" value="0.2"/>
      <Parameter name="Beam Radius" type="double" value="30e-6"/>
      <Parameter name="Path Points" type="Array(double)" value="{-40e-6, 0, 0, 40e-6, 0, 0}"/>
      <Parameter name="Path Speeds" type="Array(double)" value="{2.0}"/>
    </ParameterList>
    <ParameterList name="evaporation">
      <Parameter name="Type" type="string" value="Evaporation"/>
      <Parameter name="Latent Heat of Vaporization" type="double" value="8.88e6"/>
      <Parameter name="Molar Mass" type="double" value="0.0459"/>
      <Parameter name="Boiling Temperature" type="double" value="3315"/>
    </ParameterList>
    <ParameterList name="convection">
      <Parameter name="Type" type="string" value="Convection"/>
      <Parameter name="Heat Transfer Coefficient" type="double" value="100"/>
      <Parameter name="Ambient Temperature" type="double" value="293.15"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Melt Pool">
    <Parameter name="Substrate Regions" type="Array(string)" value="{Substrate}"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="laser_restart"/>
    <ParameterList name="fields">
      <Parameter name="Type" type="string" value="XDMF"/>
      <Parameter name="Time Interval" type="double" value="1e-5"/>
    </ParameterList>
    <ParameterList name="probes">
      <Parameter name="Type" type="string" value="Probes"/>
      <Parameter name="Step Interval" type="int" value="2"/>
      <Parameter name="Points" type="Array(double)" value="{0, 0, -5e-6, 20e-6, 0, -10e-6}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
