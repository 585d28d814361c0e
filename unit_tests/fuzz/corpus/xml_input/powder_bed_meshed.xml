<!-- Six Ti-6Al-4V particles (spheres touching each other and the substrate, a two-sphere clump, a hollow sphere;
     powder_bed_particles.csv) meshed by the "Powder Bed" geometry on a graded substrate, each particle a body of its
     own, then heated for a few steps by a Gaussian beam (the laser example's process: 100 W, absorptivity 0.2,
     beam radius 50 um, 1 m/s). The run log prints the mesh: tets, nodes, bodies, worst quality, volumes.
     With the option check (two dashes), hotm builds the mesh and stops. -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Powder">
      <Parameter name="Type" type="string" value="Powder Bed"/>
      <Parameter name="Particles File" type="string" value="powder_bed_particles.csv"/>
      <ParameterList name="Substrate">
        <Parameter name="Lower Corner" type="Array(double)" value="{-80e-6, -50e-6, -60e-6}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{80e-6, 60e-6, 0}"/>
        <Parameter name="Top Element Size" type="double" value="5e-6"/>
        <Parameter name="Bottom Element Size" type="double" value="20e-6"/>
        <Parameter name="Growth Rate" type="double" value="1.3"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="Ti-6Al-4V">
      <Parameter name="File" type="string" value="../materials/Ti-6Al-4V.xml"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="Substrate"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Powder"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="Final Time" type="double" value="1e-5"/>
    <Parameter name="Time Step" type="double" value="2e-6"/>
  </ParameterList>
  <ParameterList name="Thermal Solver"/>
  <ParameterList name="Heat Fluxes">
    <ParameterList name="laser">
      <Parameter name="Type" type="string" value="Gaussian Laser"/>
      <Parameter name="Power" type="double" value="100"/>
      <Parameter name="Absorptivity" type="double" value="0.2"/>
      <Parameter name="Beam Radius" type="double" value="50e-6"/>
      <Parameter name="Path Points" type="Array(double)" value="{-40e-6, 0, 0, 40e-6, 0, 0}"/>
      <Parameter name="Path Speeds" type="Array(double)" value="{1.0}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="powder_bed_meshed"/>
    <Parameter name="Overwrite" type="bool" value="true"/>
  </ParameterList>
</ParameterList>
