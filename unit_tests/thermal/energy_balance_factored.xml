<!-- The input of energy_balance.xml with the factored gradients ("Matrix-Free Gradients" "Factored"). Heat conduction with a flux on the top face, convection and radiation everywhere, temperature-dependent
     properties and melting with latent heat (all nonlinear in T): the
     thermal step must conserve energy, enthalpy(t) - enthalpy(0) = sum over steps of dt Q(t_n+1). -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Column">
      <Parameter name="Type" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, -2e-4}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{4e-5, 4e-5, 0}"/>
      <Parameter name="Element Size" type="double" value="2e-5"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="Steel">
      <Parameter name="Type" type="string" value="Temperature Dependent"/>
      <Parameter name="Density" type="double" value="8000"/>
      <Parameter name="Specific Heat Temperatures" type="Array(double)" value="{300, 1000, 1700}"/>
      <Parameter name="Specific Heat Values" type="Array(double)" value="{500, 650, 750}"/>
      <Parameter name="Thermal Conductivity Temperatures" type="Array(double)" value="{300, 1700}"/>
      <Parameter name="Thermal Conductivity Values" type="Array(double)" value="{15, 30}"/>
      <Parameter name="Latent Heat" type="double" value="2.7e5"/>
      <Parameter name="Melting Temperature" type="double" value="1000"/>
      <Parameter name="Melting Smoothing Width" type="double" value="20"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="Column"><Parameter name="Material" type="string" value="Steel"/>
      <Parameter name="Initial Temperature" type="double" value="300"/></ParameterList>
  </ParameterList>
  <ParameterList name="Heat Fluxes">
    <ParameterList name="Top">
      <Parameter name="Type" type="string" value="Prescribed Flux"/>
      <Parameter name="Flux" type="double" value="5e8"/>
      <Parameter name="Normal Direction" type="Array(double)" value="{0, 0, 1}"/>
      <Parameter name="Projected Area" type="bool" value="true"/>
    </ParameterList>
    <ParameterList name="Cooling">
      <Parameter name="Type" type="string" value="Convection"/>
      <Parameter name="Heat Transfer Coefficient" type="double" value="1e5"/>
      <Parameter name="Ambient Temperature" type="double" value="300"/>
    </ParameterList>
    <ParameterList name="Glow">
      <Parameter name="Type" type="string" value="Radiation"/>
      <Parameter name="Emissivity" type="double" value="0.8"/>
      <Parameter name="Ambient Temperature" type="double" value="300"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Thermal Solver">
    <ParameterList name="Linear Solver">
      <Parameter name="Matrix-Free Gradients" type="string" value="Factored"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="Final Time" type="double" value="1e-3"/>
    <Parameter name="Time Step" type="double" value="4e-5"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="energy_factored_run"/>
    
  </ParameterList>
</ParameterList>
