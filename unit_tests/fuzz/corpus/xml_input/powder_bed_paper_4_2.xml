<!-- The powder bed of the paper's sec. 4.2 (Fan et al., IJNME 2020): 312 Ti-6Al-4V particles, diameters from a
     Gaussian centred at 30 um truncated to 15-45 um, on a 1000 x 300 um substrate (its top at z = 0), poured
     under gravity and settled by DEM. Run: build/drivers/hotm-powder xml_inputs/examples/powder_bed_paper_4_2.xml
     and open hotm_runs/powder_bed_paper_4_2/particles.xmf in ParaView (Point Gaussian, scale by 'radius'). -->
<ParameterList name="HOTM Powder">
  <ParameterList name="Generator">
    <Parameter name="Number of Particles" type="int" value="312"/>
    <Parameter name="Seed" type="int" value="42"/>
    <Parameter name="Box Lower" type="Array(double)" value="{0, 0, 0}"/>
    <Parameter name="Box Upper" type="Array(double)" value="{1.0e-3, 3.0e-4, 1.5e-4}"/>
    <Parameter name="Sides" type="string" value="Walls"/>
    <Parameter name="Material Density" type="double" value="4430"/>
    <ParameterList name="Size Distribution">
      <Parameter name="Type" type="string" value="Truncated Gaussian"/>
      <!-- The paper gives the mean and the range; sigma = 5 um puts the range at +-3 sigma (an assumption). -->
      <Parameter name="Mean Diameter" type="double" value="3.0e-5"/>
      <Parameter name="Standard Deviation" type="double" value="5.0e-6"/>
      <Parameter name="Minimum Diameter" type="double" value="1.5e-5"/>
      <Parameter name="Maximum Diameter" type="double" value="4.5e-5"/>
    </ParameterList>
    <ParameterList name="Compaction">
      <Parameter name="Contact Model" type="string" value="Hertz"/>
      <Parameter name="Young's Modulus" type="double" value="1e8"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.34"/>
      <Parameter name="Restitution" type="double" value="0.5"/>
      <Parameter name="Friction Coefficient" type="double" value="0.3"/>
      <Parameter name="Rest Speed" type="double" value="1e-3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="hotm_runs/powder_bed_paper_4_2"/>
    <Parameter name="Overwrite" type="bool" value="true"/>
  </ParameterList>
</ParameterList>
