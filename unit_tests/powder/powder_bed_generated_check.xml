<!-- CI check of the "Powder Bed" geometry's Generator path (unit_tests/powder/run_generated_bed_check.py): 12
     particles drawn (a quarter with satellites, a quarter irregular), inserted, poured by DEM to a packing density of
     0.35 in a 40 um layer, and meshed coarsely on a small substrate, all in one check run of hotm. -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Powder">
      <Parameter name="Type" type="string" value="Powder Bed"/>
      <Parameter name="Relative Element Size" type="double" value="0.25"/>
      <ParameterList name="Generator">
        <Parameter name="Number of Particles" type="int" value="12"/>
        <Parameter name="Seed" type="int" value="3"/>
        <Parameter name="Box Lower" type="Array(double)" value="{0, 0, 0}"/>
        <Parameter name="Box Upper" type="Array(double)" value="{8e-5, 8e-5, 1.6e-4}"/>
        <Parameter name="Material Density" type="double" value="4430"/>
        <ParameterList name="Size Distribution">
          <Parameter name="Type" type="string" value="Truncated Gaussian"/>
          <Parameter name="Mean Diameter" type="double" value="3e-5"/>
          <Parameter name="Standard Deviation" type="double" value="5e-6"/>
          <Parameter name="Minimum Diameter" type="double" value="2e-5"/>
          <Parameter name="Maximum Diameter" type="double" value="4e-5"/>
        </ParameterList>
        <ParameterList name="Shapes">
          <Parameter name="Satellite Fraction" type="double" value="0.25"/>
          <Parameter name="Irregular Fraction" type="double" value="0.25"/>
        </ParameterList>
        <ParameterList name="Compaction">
          <Parameter name="Friction Coefficient" type="double" value="0.3"/>
          <Parameter name="Target Packing Density" type="double" value="0.35"/>
          <Parameter name="Layer Thickness" type="double" value="4e-5"/>
          <Parameter name="Progress Interval" type="int" value="0"/>
        </ParameterList>
      </ParameterList>
      <ParameterList name="Substrate">
        <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, -3e-5}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{8e-5, 8e-5, 0}"/>
        <Parameter name="Top Element Size" type="double" value="8e-6"/>
        <Parameter name="Bottom Element Size" type="double" value="2e-5"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="Ti-6Al-4V">
      <Parameter name="File" type="string" value="../../xml_inputs/materials/Ti-6Al-4V.xml"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="Substrate"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Powder"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="Final Time" type="double" value="1e-6"/>
    <Parameter name="Time Step" type="double" value="1e-6"/>
  </ParameterList>
  <ParameterList name="Thermal Solver"/>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="powder_bed_generated_check"/>
  </ParameterList>
</ParameterList>
