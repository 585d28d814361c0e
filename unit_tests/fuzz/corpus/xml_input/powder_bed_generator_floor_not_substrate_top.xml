<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Block">
      <Parameter name="Type" type="string" value="Powder Bed"/>
      <ParameterList name="Generator"><Parameter name="Number of Particles" type="int" value="5"/>
        <Parameter name="Box Lower" type="Array(double)" value="{0, 0, 1e-5}"/><Parameter name="Box Upper" type="Array(double)" value="{1e-4, 1e-4, 2e-4}"/>
        <Parameter name="Material Density" type="double" value="4430"/>
        <ParameterList name="Size Distribution"><Parameter name="Type" type="string" value="Truncated Gaussian"/>
          <Parameter name="Mean Diameter" type="double" value="3e-5"/><Parameter name="Standard Deviation" type="double" value="5e-6"/>
          <Parameter name="Minimum Diameter" type="double" value="1.5e-5"/><Parameter name="Maximum Diameter" type="double" value="4.5e-5"/>
        </ParameterList></ParameterList>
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
