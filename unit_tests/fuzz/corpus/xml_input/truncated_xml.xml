<ParameterList name="HOTM">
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
      <Parame