<!-- Template of the thermal-step benchmark, run by bench/run_thermal_bench.sh, which replaces @ELEMENT_SIZE@,
     @MATERIAL@, @OPERATOR@, @PRECONDITIONER@, @GRADIENTS@, @CORRECTION@, @FINAL_TIME@, @MOTION@ (empty, or a
     "Prescribed Motion" list) and @RUN_DIRECTORY@ (this file is not a valid input as it stands).
     A Gmsh box of 200 x 100 x 100 um with a uniform flux of 2e8 W/m^2 on its top face, gamma 1.8, two backward
     Euler steps of 2 us (sqrt(alpha dt) is about one element at the benchmark size). Two materials: Ti-6Al-4V-like
     with constant properties (the step is linear: one Newton iteration, as in laplacianFoam) or with
     temperature-dependent specific heat and conductivity (a few Newton iterations per step). Without a
     "Prescribed Motion" the nodes do not move: the pattern is built in the first step and reused after. "Element Size" 1.95e-6 gives about
     211,000 nodes and 1.2 million material points. Output: only the initial and final states, no material points. -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Block">
      <Parameter name="Type" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, -1e-4}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{2e-4, 1e-4, 0}"/>
      <Parameter name="Element Size" type="double" value="@ELEMENT_SIZE@"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="constant">
      <Parameter name="Type" type="string" value="Constant Properties"/>
      <Parameter name="Density" type="double" value="4430"/>
      <Parameter name="Specific Heat" type="double" value="546"/>
      <Parameter name="Thermal Conductivity" type="double" value="7"/>
    </ParameterList>
    <ParameterList name="temperature-dependent">
      <Parameter name="Type" type="string" value="Temperature Dependent"/>
      <Parameter name="Density" type="double" value="4430"/>
      <Parameter name="Specific Heat Temperatures" type="Array(double)" value="{300, 1000, 1900}"/>
      <Parameter name="Specific Heat Values" type="Array(double)" value="{546, 650, 750}"/>
      <Parameter name="Thermal Conductivity Temperatures" type="Array(double)" value="{300, 1900}"/>
      <Parameter name="Thermal Conductivity Values" type="Array(double)" value="{7, 28}"/>
      <Parameter name="Latent Heat" type="double" value="2.86e5"/>
      <Parameter name="Melting Temperature" type="double" value="1928"/>
      <Parameter name="Melting Smoothing Width" type="double" value="20"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="Block">
      <Parameter name="Material" type="string" value="@MATERIAL@"/>
      <Parameter name="Initial Temperature" type="double" value="300"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Meshfree">
    <Parameter name="Gamma" type="double" value="1.8"/>
  </ParameterList>
  <ParameterList name="Heat Fluxes">
    <ParameterList name="Top">
      <Parameter name="Type" type="string" value="Prescribed Flux"/>
      <Parameter name="Flux" type="double" value="2e8"/>
      <Parameter name="Normal Direction" type="Array(double)" value="{0, 0, 1}"/>
      <Parameter name="Projected Area" type="bool" value="true"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Thermal Solver">
    <Parameter name="Integration Correction" type="string" value="@CORRECTION@"/>
    <ParameterList name="Linear Solver">
      <Parameter name="Operator" type="string" value="@OPERATOR@"/>
      <Parameter name="Preconditioner Type" type="string" value="@PRECONDITIONER@"/>
      <Parameter name="Matrix-Free Gradients" type="string" value="@GRADIENTS@"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="Final Time" type="double" value="@FINAL_TIME@"/>
    <Parameter name="Time Step" type="double" value="2e-6"/>
  </ParameterList>
  @MOTION@
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="@RUN_DIRECTORY@"/>
    <ParameterList name="fields">
      <Parameter name="Type" type="string" value="XDMF"/>
      <Parameter name="Step Interval" type="int" value="100000"/>
      <Parameter name="Material Points" type="bool" value="false"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
