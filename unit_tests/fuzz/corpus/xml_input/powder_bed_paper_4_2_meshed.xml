<!-- The powder bed of the paper's sec. 4.2 (Fan et al., IJNME 2020) generated, compacted and meshed in one hotm run:
     312 Ti-6Al-4V particles, diameters from a Gaussian centred at 30 um truncated to 15-45 um (the generator of
     docs/powder_bed.md, as in powder_bed_paper_4_2.xml), poured under gravity onto a 1000 x 300 x 100 um substrate
     and settled by DEM, then meshed by the "Powder Bed" geometry (docs/powder_bed_meshing.md), every particle a body
     of its own, the substrate graded from 6 um at its top to 30 um at its bottom. One short thermal step writes the
     fields: open hotm_runs/powder_bed_paper_4_2_meshed/fields.xmf in ParaView and colour by body_id.
     Run: scripts/hotm-run-example xml_inputs/examples/powder_bed_paper_4_2_meshed.xml -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Powder">
      <Parameter name="Type" type="string" value="Powder Bed"/>
      <Parameter name="Relative Element Size" type="double" value="0.15"/>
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
      <ParameterList name="Substrate">
        <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, -1e-4}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{1e-3, 3e-4, 0}"/>
        <Parameter name="Top Element Size" type="double" value="6e-6"/>
        <Parameter name="Bottom Element Size" type="double" value="3e-5"/>
        <Parameter name="Growth Rate" type="double" value="1.3"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="Ti-6Al-4V">
      <Parameter name="File" type="string" value="../materials/Ti-6Al-4V.xml"/>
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
    <Parameter name="Run Directory" type="string" value="powder_bed_paper_4_2_meshed"/>
    <Parameter name="Overwrite" type="bool" value="true"/>
  </ParameterList>
</ParameterList>
