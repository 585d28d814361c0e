<!-- Three Ti-6Al-4V powder particles 1 um above a substrate, meshed with Gmsh, dropped to nodes and material
     points, distributed over the MPI ranks and moved by a prescribed rigid rotation: every step rebuilds the LME
     shape functions in the current configuration and updates the material points (the OTM kinematics). The
     thermal and mechanical solvers come in later releases. Open <Run Directory>/fields.xmf in ParaView.
     Element sizes are kept similar across the bodies: see docs/meshfree.md, "Known limits". -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Substrate">
      <Parameter name="Type" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-100e-6, -60e-6, -30e-6}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{100e-6, 60e-6, 0}"/>
      <Parameter name="Element Size" type="double" value="6e-6"/>
    </ParameterList>
    <ParameterList name="Particle 1">
      <Parameter name="Type" type="string" value="Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{-60e-6, 0, 16e-6}"/>
      <Parameter name="Radius" type="double" value="15e-6"/>
      <Parameter name="Element Size" type="double" value="5e-6"/>
    </ParameterList>
    <ParameterList name="Particle 2">
      <Parameter name="Type" type="string" value="Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{-20e-6, 10e-6, 21e-6}"/>
      <Parameter name="Radius" type="double" value="20e-6"/>
      <Parameter name="Element Size" type="double" value="5e-6"/>
    </ParameterList>
    <ParameterList name="Particle 3">
      <Parameter name="Type" type="string" value="Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{35e-6, -15e-6, 13e-6}"/>
      <Parameter name="Radius" type="double" value="12e-6"/>
      <Parameter name="Element Size" type="double" value="4e-6"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <!-- Ti-6Al-4V: density, liquidus as printed in the paper's Table 1 (4430 kg/m^3, 1883 K); room-temperature
         specific heat 546 J/(kg K) and conductivity 6.7 W/(m K) from Mills, Recommended Values of Thermophysical
         Properties for Selected Commercial Alloys (2002). -->
    <ParameterList name="Ti-6Al-4V">
      <Parameter name="Type" type="string" value="Constant Properties"/>
      <Parameter name="Density" type="double" value="4430"/>
      <Parameter name="Specific Heat" type="double" value="546"/>
      <Parameter name="Thermal Conductivity" type="double" value="6.7"/>
      <Parameter name="Melting Temperature" type="double" value="1883"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="Substrate"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Particle 1"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Particle 2"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Particle 3"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="Final Time" type="double" value="1e-3"/>
    <Parameter name="Time Step" type="double" value="1e-5"/>
  </ParameterList>
  <ParameterList name="Prescribed Motion">
    <Parameter name="Angular Velocity" type="Array(double)" value="{0, 0, 1570.8}"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="powder_on_substrate"/>
    <Parameter name="Overwrite" type="bool" value="true"/>
    <ParameterList name="fields">
      <Parameter name="Type" type="string" value="XDMF"/>
      <Parameter name="Step Interval" type="int" value="10"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
