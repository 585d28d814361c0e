<!-- A Ti-6Al-4V block on a fixed base, heated through by a volumetric source until it melts, slumps under
     gravity: the coupled thermo-mechanical step (explicit OTM mechanics with the phase-aware stress model, the
     implicit thermal step every Time/Time Step on the deformed configuration, the mechanical dissipation as its
     heat source). Gravity is raised to 1e5 m/s^2 so that the slump happens within the simulated 80 us (at 9.81
     m/s^2 it takes ~5 ms); the wave speed is capped at 60 m/s (about 10x the flow speed sqrt(g H) ~ 4.5 m/s), a
     weakly compressible liquid and a softened solid, which makes the stable step 1e-7 s instead of 7e-10 s.
     Energy: time_history.csv has the kinetic, stored, dissipated and gravitational energies and the enthalpy
     against the heat brought in; run.log ends with the balance. -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Block">
      <Parameter name="Type" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{2e-4, 2e-4, 2e-4}"/>
      <Parameter name="Element Size" type="double" value="2.5e-5"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="Ti-6Al-4V"><Parameter name="File" type="string" value="../materials/Ti-6Al-4V.xml"/></ParameterList>
  </ParameterList>
  <ParameterList name="Stress Models">
    <ParameterList name="Ti-6Al-4V"><Parameter name="File" type="string" value="../materials/Ti-6Al-4V_mechanics.xml"/></ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="Block">
      <Parameter name="Material" type="string" value="Ti-6Al-4V"/>
      <Parameter name="Stress Model" type="string" value="Ti-6Al-4V"/>
      <Parameter name="Initial Temperature" type="double" value="1600"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Mechanics">
    <Parameter name="Gravity" type="Array(double)" value="{0, 0, -1e5}"/>
    <Parameter name="Wave Speed Ceiling" type="double" value="60"/>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Base">
        <Parameter name="Components" type="string" value="xyz"/>
        <Parameter name="Box Lower" type="Array(double)" value="{-1, -1, -1e-7}"/>
        <Parameter name="Box Upper" type="Array(double)" value="{1, 1, 1e-7}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Thermal Solver"/>
  <ParameterList name="Heat Fluxes">
    <ParameterList name="Heater">
      <Parameter name="Type" type="string" value="Volumetric Source"/>
      <Parameter name="Power Density" type="double" value="3e14"/>
      <Parameter name="Box Lower" type="Array(double)" value="{-1, -1, 5e-5}"/>
      <Parameter name="Box Upper" type="Array(double)" value="{1, 1, 1}"/>
      <Parameter name="End Time" type="double" value="2e-5"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="Final Time" type="double" value="8e-5"/>
    <Parameter name="Time Step" type="double" value="1e-6"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="melting_block_slump"/>
    <Parameter name="Overwrite" type="bool" value="true"/>
    <ParameterList name="fields">
      <Parameter name="Type" type="string" value="XDMF"/>
      <Parameter name="Time Interval" type="double" value="5e-6"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
