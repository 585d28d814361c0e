<ParameterList name="HOTM Powder">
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
    <ParameterList name="Shapes">
      <Parameter name="Irregular Fraction" type="double" value="0.5"/>
      <Parameter name="Irregular Spheres" type="int" value="2"/>
      <Parameter name="Irregular Aspect Ratio Maximum" type="double" value="1.9"/>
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
