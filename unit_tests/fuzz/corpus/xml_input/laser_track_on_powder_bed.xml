<!-- The laser example (laser_track_on_powder.xml) with its bed from the "Powder Bed" geometry: the same five
     particles, read from laser_track_particles.csv, each meshed as a body of its own, on a substrate graded from
     6 um at its top to 12 um (the example's own substrate is a uniform 8 um Box). Everything else is the example's:
     its comment describes the process, the material, the evaporation and what to open in ParaView. The particles
     lie 1 um above the substrate, more than the contact gap, so none is cut. -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <!-- The bed from a particle list; a generated bed takes a "Generator" sublist here instead of "Particles File"
         once the generator is wired in (the sublist is reserved: today it is an input error). -->
    <ParameterList name="Powder">
      <Parameter name="Type" type="string" value="Powder Bed"/>
      <Parameter name="Particles File" type="string" value="laser_track_particles.csv"/>
      <!-- Relative Element Size: the default 0.1 of the diameter, 2.6 to 3.4 um for these radii (the
           hand-written example's 6 um, 0.2 of the diameter, leaves the particles' mesh 6% short of their volume). -->
      <ParameterList name="Substrate">
        <Parameter name="Lower Corner" type="Array(double)" value="{-120e-6, -80e-6, -50e-6}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{120e-6, 80e-6, 0}"/>
        <!-- 6 um under the particles and the beam, growing with depth to 12 um. -->
        <Parameter name="Top Element Size" type="double" value="6e-6"/>
        <Parameter name="Bottom Element Size" type="double" value="12e-6"/>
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
    <Parameter name="Run Directory" type="string" value="laser_track_on_powder_bed"/>
    <Parameter name="Overwrite" type="bool" value="true"/>
    <ParameterList name="fields">
      <Parameter name="Type" type="string" value="XDMF"/>
      <Parameter name="Time Interval" type="double" value="1e-5"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
