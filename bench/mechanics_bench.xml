<!-- Mechanics benchmark (bench/run_mechanics_bench.sh): a Newtonian liquid block of ~110,000 material points
     (Ti-6Al-4V-like, wave speed capped at 50 m/s) on a fixed base, deforming under a strong gravity; every step
     moves the nodes, updates the points, rebuilds the connectivity (search + LME), the corrected gradients, the
     stresses and the forces. 20 steps after set-up. -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Block">
      <Parameter name="Type" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{1e-4, 5e-5, 5e-5}"/>
      <Parameter name="Element Size" type="double" value="2.2e-6"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="Ti-6Al-4V">
      <Parameter name="Type" type="string" value="Constant Properties"/>
      <Parameter name="Density" type="double" value="4430"/>
      <Parameter name="Specific Heat" type="double" value="546"/>
      <Parameter name="Thermal Conductivity" type="double" value="6.7"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Stress Models">
    <ParameterList name="Liquid">
      <Parameter name="Type" type="string" value="Newtonian Liquid"/>
      <Parameter name="Bulk Modulus" type="double" value="1.2e11"/>
      <Parameter name="Viscosity" type="double" value="4e-3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="Block">
      <Parameter name="Material" type="string" value="Ti-6Al-4V"/>
      <Parameter name="Stress Model" type="string" value="Liquid"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Meshfree">
    <Parameter name="Gamma" type="double" value="1.8"/>
  </ParameterList>
  <ParameterList name="Mechanics">
    <Parameter name="Gravity" type="Array(double)" value="{0, 0, -1e7}"/>
    <Parameter name="Wave Speed Ceiling" type="double" value="50"/>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Base">
        <Parameter name="Box Lower" type="Array(double)" value="{-1, -1, -1e-9}"/>
        <Parameter name="Box Upper" type="Array(double)" value="{1, 1, 1e-9}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="Final Time" type="double" value="1"/>
    <Parameter name="Time Step" type="double" value="1e-6"/>
    <Parameter name="Maximum Steps" type="int" value="20"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="mechanics_bench_run"/>
    <ParameterList name="fields">
      <Parameter name="Type" type="string" value="XDMF"/>
      <Parameter name="Step Interval" type="int" value="1000"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
