<!-- A single laser track over five Ti-6Al-4V powder particles lying 1 um above a Ti-6Al-4V substrate: the
     implicit thermal solver with latent heat, a moving Gaussian beam with shadows, convection, radiation and
     evaporative cooling, and the melt-pool metrics (pool size every step, track width and depth, melted-particle
     ratio). Heat conduction only: the particles do not move or flow yet (mechanics comes in a later release), and
     they touch the substrate thermally through the LME supports that reach across the 1 um gap.
     Process: 100 W at 1 m/s, absorptivity 0.2 and beam radius 50 um (the paper's Table 1 and sec. 4.2).
     Material: read from xml_inputs/materials/Ti-6Al-4V.xml (its sources and choices are documented there).
     Evaporation: latent heat of vaporization 8.88e6 J/kg = 425 kJ/mol / 47.867 g/mol, the enthalpy of vaporization
     of pure titanium at its boiling point (CRC Handbook of Chemistry and Physics) [value from memory, not
     checked against the handbook]; molar mass 0.0459 kg/mol, that of 90 Ti / 6 Al / 4 V by mass; boiling
     temperature 3315 K as in the material file. Runs in a few minutes on 2 ranks; open
     <Run Directory>/fields.xmf in ParaView (colour the material points by "temperature" or "phase"). -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Substrate">
      <Parameter name="Type" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-120e-6, -80e-6, -50e-6}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{120e-6, 80e-6, 0}"/>
      <Parameter name="Element Size" type="double" value="8e-6"/>
    </ParameterList>
    <ParameterList name="Particle 1">
      <Parameter name="Type" type="string" value="Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{-60e-6, -4e-6, 16e-6}"/>
      <Parameter name="Radius" type="double" value="15e-6"/>
      <Parameter name="Element Size" type="double" value="6e-6"/>
    </ParameterList>
    <ParameterList name="Particle 2">
      <Parameter name="Type" type="string" value="Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{-25e-6, 18e-6, 15e-6}"/>
      <Parameter name="Radius" type="double" value="14e-6"/>
      <Parameter name="Element Size" type="double" value="6e-6"/>
    </ParameterList>
    <ParameterList name="Particle 3">
      <Parameter name="Type" type="string" value="Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{-22e-6, -20e-6, 14e-6}"/>
      <Parameter name="Radius" type="double" value="13e-6"/>
      <Parameter name="Element Size" type="double" value="6e-6"/>
    </ParameterList>
    <ParameterList name="Particle 4">
      <Parameter name="Type" type="string" value="Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{15e-6, 2e-6, 18e-6}"/>
      <Parameter name="Radius" type="double" value="17e-6"/>
      <Parameter name="Element Size" type="double" value="6e-6"/>
    </ParameterList>
    <ParameterList name="Particle 5">
      <Parameter name="Type" type="string" value="Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{55e-6, -10e-6, 16e-6}"/>
      <Parameter name="Radius" type="double" value="15e-6"/>
      <Parameter name="Element Size" type="double" value="6e-6"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="Ti-6Al-4V">
      <Parameter name="File" type="string" value="../materials/Ti-6Al-4V.xml"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="Substrate"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Particle 1"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Particle 2"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Particle 3"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Particle 4"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Particle 5"><Parameter name="Material" type="string" value="Ti-6Al-4V"/></ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="Final Time" type="double" value="1.8e-4"/>
    <Parameter name="Time Step" type="double" value="2e-6"/>
    <Parameter name="Adaptive" type="bool" value="true"/>
    <Parameter name="Maximum Temperature Change" type="double" value="500"/>
  </ParameterList>
  <ParameterList name="Thermal Solver"/>
  <ParameterList name="Heat Fluxes">
    <ParameterList name="laser">
      <Parameter name="Type" type="string" value="Gaussian Laser"/>
      <Parameter name="Power" type="double" value="100"/>
      <Parameter name="Absorptivity" type="double" value="0.2"/>
      <Parameter name="Beam Radius" type="double" value="50e-6"/>
      <Parameter name="Path Points" type="Array(double)" value="{-80e-6, 0, 0, 80e-6, 0, 0}"/>
      <Parameter name="Path Speeds" type="Array(double)" value="{1.0}"/>
    </ParameterList>
    <ParameterList name="evaporation">
      <Parameter name="Type" type="string" value="Evaporation"/>
      <Parameter name="Latent Heat of Vaporization" type="double" value="8.88e6"/>
      <Parameter name="Molar Mass" type="double" value="0.0459"/>
      <Parameter name="Boiling Temperature" type="double" value="3315"/>
    </ParameterList>
    <!-- Argon at room temperature; 100 W/(m^2 K) is the physical order of the paper's convective coefficient. -->
    <ParameterList name="convection">
      <Parameter name="Type" type="string" value="Convection"/>
      <Parameter name="Heat Transfer Coefficient" type="double" value="100"/>
      <Parameter name="Ambient Temperature" type="double" value="293.15"/>
    </ParameterList>
    <!-- Emissivity 0.1: the paper's Table 1. -->
    <ParameterList name="radiation">
      <Parameter name="Type" type="string" value="Radiation"/>
      <Parameter name="Emissivity" type="double" value="0.1"/>
      <Parameter name="Ambient Temperature" type="double" value="293.15"/>
    </ParameterList>
  </ParameterList>
  <!-- The track's mean width and depth leave out its first and last 40 um; the melted-particle ratio counts the
       particles whose centre is within the beam radius of the track's axis. -->
  <ParameterList name="Melt Pool">
    <Parameter name="Substrate Regions" type="Array(string)" value="{Substrate}"/>
    <Parameter name="Track Start" type="double" value="-40e-6"/>
    <Parameter name="Track End" type="double" value="40e-6"/>
    <Parameter name="Particle Box Lower" type="Array(double)" value="{-1, -50e-6, -1}"/>
    <Parameter name="Particle Box Upper" type="Array(double)" value="{1, 50e-6, 1}"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="laser_track_on_powder"/>
    <Parameter name="Overwrite" type="bool" value="true"/>
    <ParameterList name="fields">
      <Parameter name="Type" type="string" value="XDMF"/>
      <Parameter name="Time Interval" type="double" value="1e-5"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
