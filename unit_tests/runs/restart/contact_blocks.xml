<!-- Restart test with seizing contact (unit_tests/runs/run_restart.py contact): a hot block hits a cold one 30 um away at 2 m/s and sticks. -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="A"><Parameter name="Type" type="string" value="Box"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/><Parameter name="Upper Corner" type="Array(double)" value="{0.0001, 0.0001, 0.0001}"/>
    <Parameter name="Element Size" type="double" value="4e-05"/></ParameterList>
    <ParameterList name="B"><Parameter name="Type" type="string" value="Box"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{0.00013, 0, 0}"/><Parameter name="Upper Corner" type="Array(double)" value="{0.00023, 0.0001, 0.0001}"/>
    <Parameter name="Element Size" type="double" value="4e-05"/></ParameterList>
  </ParameterList>
  <ParameterList name="Materials"><ParameterList name="Solid"><Parameter name="Type" type="string" value="Constant Properties"/>
    <Parameter name="Density" type="double" value="1000.0"/><Parameter name="Specific Heat" type="double" value="500.0"/><Parameter name="Thermal Conductivity" type="double" value="2000.0"/>
  </ParameterList></ParameterList>
  <ParameterList name="Stress Models"><ParameterList name="Model"><Parameter name="Type" type="string" value="Thermo Elastic"/><Parameter name="Bulk Modulus" type="double" value="10000000.0"/><Parameter name="Poisson's Ratio" type="double" value="0.25"/><Parameter name="Thermal Expansion Coefficient" type="double" value="0"/><Parameter name="Reference Temperature" type="double" value="293.15"/></ParameterList></ParameterList>
  <ParameterList name="Regions">
  <ParameterList name="A"><Parameter name="Material" type="string" value="Solid"/>
    <Parameter name="Stress Model" type="string" value="Model"/><Parameter name="Initial Velocity" type="Array(double)" value="{2, 0, 0}"/>
    <Parameter name="Initial Temperature" type="double" value="400"/></ParameterList>
  <ParameterList name="B"><Parameter name="Material" type="string" value="Solid"/>
    <Parameter name="Stress Model" type="string" value="Model"/><Parameter name="Initial Velocity" type="Array(double)" value="{0, 0, 0}"/>
    <Parameter name="Initial Temperature" type="double" value="300"/></ParameterList>
  </ParameterList>
  <ParameterList name="Mechanics"><Parameter name="Gravity" type="Array(double)" value="{0.0, 0.0, 0.0}"/><Parameter name="CFL Safety Factor" type="double" value="0.3"/>
    <Parameter name="Artificial Viscosity" type="bool" value="false"/><Parameter name="Momentum Relumping" type="bool" value="true"/></ParameterList>
  <ParameterList name="Thermal Solver"/><ParameterList name="Time"><Parameter name="Final Time" type="double" value="1.2e-05"/><Parameter name="Time Step" type="double" value="1e-06"/>
  </ParameterList>
  <ParameterList name="Output"><Parameter name="Run Directory" type="string" value="contact"/><Parameter name="Time History Interval" type="int" value="1"/>
    <ParameterList name="fields"><Parameter name="Type" type="string" value="XDMF"/><Parameter name="Time Interval" type="double" value="2e-6"/></ParameterList>
  </ParameterList>
</ParameterList>
