<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Block">
      <Parameter name="Type" type="string" value="Powder Bed"/>
      <Parameter name="Particles File" type="string" value="powder_sunk.csv"/>
      <ParameterList name="Generator"><Parameter name="Particles" type="int" value="10"/></ParameterList>
      <ParameterList name="Substrate">
        <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, -5e-5}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{1e-4, 1e-4, 0}"/>
        <Parameter name="Bottom Element Size" type="double" value="4e-5"/>
      </ParameterList>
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
