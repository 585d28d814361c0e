<!-- An elastic column (200 x 200 x 400 um, steel-like) on a fixed base with roller sides, under a gravity of
     1e7 m/s^2, for 2 us (about 1,150 explicit steps): unit_tests/mechanics/check_column.py checks the energy balance,
     the agreement of 1 and 2 ranks and the rank count. -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Block">
      <Parameter name="Type" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{2e-4, 2e-4, 4e-4}"/>
      <Parameter name="Element Size" type="double" value="4e-5"/>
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
  <ParameterList name="Stress Models">
    <ParameterList name="Elastic">
      <Parameter name="Type" type="string" value="Thermo Elastic"/>
      <Parameter name="Bulk Modulus" type="double" value="1.6e11"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="Block">
      <Parameter name="Material" type="string" value="Steel"/>
      <Parameter name="Stress Model" type="string" value="Elastic"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Mechanics">
    <Parameter name="Gravity" type="Array(double)" value="{0, 0, -1e7}"/>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Base">
        <Parameter name="Components" type="string" value="z"/>
        <Parameter name="Box Lower" type="Array(double)" value="{-1, -1, -1e-6}"/>
        <Parameter name="Box Upper" type="Array(double)" value="{1, 1, 1e-6}"/>
      </ParameterList>
      <ParameterList name="SidesX">
        <Parameter name="Components" type="string" value="x"/>
        <Parameter name="Box Lower" type="Array(double)" value="{-1e-6, -1, -1}"/>
        <Parameter name="Box Upper" type="Array(double)" value="{1e-6, 1, 1}"/>
      </ParameterList>
      <ParameterList name="SidesX2">
        <Parameter name="Components" type="string" value="x"/>
        <Parameter name="Box Lower" type="Array(double)" value="{1.99e-4, -1, -1}"/>
        <Parameter name="Box Upper" type="Array(double)" value="{1, 1, 1}"/>
      </ParameterList>
      <ParameterList name="SidesY">
        <Parameter name="Components" type="string" value="y"/>
        <Parameter name="Box Lower" type="Array(double)" value="{-1, -1e-6, -1}"/>
        <Parameter name="Box Upper" type="Array(double)" value="{1, 1e-6, 1}"/>
      </ParameterList>
      <ParameterList name="SidesY2">
        <Parameter name="Components" type="string" value="y"/>
        <Parameter name="Box Lower" type="Array(double)" value="{-1, 1.99e-4, -1}"/>
        <Parameter name="Box Upper" type="Array(double)" value="{1, 1, 1}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="Final Time" type="double" value="2e-6"/>
    <Parameter name="Time Step" type="double" value="1e-7"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="gravity_column_run"/>
    <Parameter name="Status Interval" type="int" value="100"/>
    <ParameterList name="fields">
      <Parameter name="Type" type="string" value="XDMF"/>
      <Parameter name="Time Interval" type="double" value="5e-7"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
