<!-- The example traction plugin in a mechanics run: a cube fixed at its base, the Ramped Pressure on its top face (force
     -2e5 Pa x 1e-8 m^2 = -2e-3 N in z once ramped up). -->
<ParameterList name="HOTM">
  <ParameterList name="Plugins">
    <Parameter name="Libraries" type="Array(string)" value="{./libhotm_example_plugin.so}"/>
  </ParameterList>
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
      <Parameter name="Type" type="string" value="Linear Conductivity"/>
      <Parameter name="Density" type="double" value="8000"/>
      <Parameter name="Specific Heat" type="double" value="500"/>
      <Parameter name="Conductivity" type="double" value="20"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Stress Models">
    <ParameterList name="Steel">
      <Parameter name="Type" type="string" value="Thermo Elastic"/>
      <Parameter name="Bulk Modulus" type="double" value="1.6e11"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="Block">
      <Parameter name="Material" type="string" value="Steel"/>
      <Parameter name="Stress Model" type="string" value="Steel"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Mechanics">
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Base">
        <Parameter name="Components" type="string" value="xyz"/>
        <Parameter name="Box Lower" type="Array(double)" value="{-1, -1, -1e-7}"/>
        <Parameter name="Box Upper" type="Array(double)" value="{1, 1, 1e-7}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Tractions">
    <ParameterList name="Press">
      <Parameter name="Type" type="string" value="Ramped Pressure"/>
      <Parameter name="Pressure" type="double" value="2e5"/>
      <Parameter name="Ramp Time" type="double" value="1e-8"/>
      <!-- The nodes of the top face z = 1e-4 m (edges and corners included: their area vectors' z parts add up
           to the face's area). -->
      <Parameter name="Box Lower" type="Array(double)" value="{-1, -1, 0.99e-4}"/>
      <Parameter name="Box Upper" type="Array(double)" value="{1, 1, 1}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="Final Time" type="double" value="4e-8"/>
    <Parameter name="Time Step" type="double" value="1e-8"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="plugin_mechanics_run"/>
  </ParameterList>
</ParameterList>
