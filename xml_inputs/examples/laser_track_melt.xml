<!-- The main job's thermo-mechanical successor (issue 17 item 6, docs/main_job.md): the single laser track of
     laser_track_on_powder.xml over five Ti-6Al-4V powder particles lying 1 um above a Ti-6Al-4V substrate,
     thermo-mechanical: the implicit thermal solver with latent heat (a moving Gaussian beam with shadows,
     convection, radiation and evaporative cooling) coupled to explicit OTM mechanics (the phase-aware stress
     model, gravity, surface tension and recoil pressure on the free surface, OTM seizing contact between the
     bodies), so that the particles melt, flow and merge with the substrate; the melt-pool metrics (pool size every
     step, track width and depth, melted-particle ratio) are measured on the moved configuration. docs/main_job.md
     has what it shows, what it costs and why each setting is what it is.
     Process: 100 W at 1 m/s, absorptivity 0.2 and beam radius 50 um (the paper's Table 1 and sec. 4.2).
     Material: xml_inputs/materials/Ti-6Al-4V.xml (thermal) and Ti-6Al-4V_mechanics.xml (stress model); their
     sources and choices are documented there.
     Evaporation: latent heat of vaporization 8.88e6 J/kg = 425 kJ/mol / 47.867 g/mol, the enthalpy of vaporization
     of pure titanium at its boiling point (CRC Handbook of Chemistry and Physics) [value from memory, not
     checked against the handbook]; molar mass 0.0459 kg/mol, that of 90 Ti / 6 Al / 4 V by mass; boiling
     temperature 3315 K as in the material file. The recoil pressure uses the same three values, so that its
     saturation pressure is the evaporation flux's (docs/free_surface.md).
     Contact: the default OTM seizing contact (Meshfree/Contact = Seizing, Contact Distance 0.5 h, docs/contact.md):
     the particles' 1 um gap is below 0.5 h (h ~ 4 um), so a particle seizes the substrate where it approaches it
     (it does at once, under gravity), and surface nodes that another body's supports reach carry no surface loads.
     Open <Run Directory>/fields.xmf in ParaView (colour the material points by "temperature" or "phase"), or
     render it with tools/render_track.py. -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Substrate">
      <Parameter name="Type" type="string" value="Box"/>
      <!-- 220 x 128 x 40 um, 10 um elements (the thermal-only job had 240 x 160 x 50 um at 8 um): 5,670 instead
           of 18,139 points, since every point now costs an explicit step every ~30 ns. It still reaches 30 um past
           the ends of the scan, 24 um beside the widest pool (half width ~40 um) and 40 um below the top, twice the
           diffusion length sqrt(alpha t) ~ 17 um over the ~100 us a section stays hot (alpha = 2.9e-6 m^2/s). -->
      <Parameter name="Lower Corner" type="Array(double)" value="{-110e-6, -64e-6, -40e-6}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{110e-6, 64e-6, 0}"/>
      <Parameter name="Element Size" type="double" value="10e-6"/>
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
  <ParameterList name="Stress Models">
    <ParameterList name="Ti-6Al-4V">
      <Parameter name="File" type="string" value="../materials/Ti-6Al-4V_mechanics.xml"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="Substrate"><Parameter name="Material" type="string" value="Ti-6Al-4V"/><Parameter name="Stress Model" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Particle 1"><Parameter name="Material" type="string" value="Ti-6Al-4V"/><Parameter name="Stress Model" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Particle 2"><Parameter name="Material" type="string" value="Ti-6Al-4V"/><Parameter name="Stress Model" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Particle 3"><Parameter name="Material" type="string" value="Ti-6Al-4V"/><Parameter name="Stress Model" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Particle 4"><Parameter name="Material" type="string" value="Ti-6Al-4V"/><Parameter name="Stress Model" type="string" value="Ti-6Al-4V"/></ParameterList>
    <ParameterList name="Particle 5"><Parameter name="Material" type="string" value="Ti-6Al-4V"/><Parameter name="Stress Model" type="string" value="Ti-6Al-4V"/></ParameterList>
  </ParameterList>
  <!-- The beam reaches the end of its path at 160 us. The thermal step every 1 us (the beam moves 1 um, a tenth
       of an element); not adaptive: with mechanics the adaptive controller's step fell to the mechanical step
       (~20 ns) once the particles neared melting and stayed there (316 thermal steps in the first 5 us), which made
       the thermal step 70% of the run (docs/main_job.md). -->
  <ParameterList name="Time">
    <Parameter name="Final Time" type="double" value="1.6e-4"/>
    <Parameter name="Time Step" type="double" value="1e-6"/>
  </ParameterList>
  <!-- The mechanical step is the stable one: the points' CFL step 0.3 h / (c + 2 nu / (rho h)) ~ 31 ns (h ~ 4 um in
       the particles), or the nodes' stable step (lumped masses) where a node has lost most of its mass. -->
  <ParameterList name="Mechanics">
    <!-- m/s^2: physical gravity (negligible at this scale: rho g R ~ 1 Pa against sigma / R ~ 1e5 Pa). -->
    <Parameter name="Gravity" type="Array(double)" value="{0, 0, -9.81}"/>
    <!-- m/s: the liquid and the solid are weakly compressible with this sound speed (the step follows it). The
         capillary speed sqrt(sigma / (rho R)) is ~5 m/s for R = 15 um, so 40 m/s keeps the Mach number ~0.1
         (density changes ~1%); the softened solid (rho c^2 = 7 MPa instead of ~160 GPa) then deforms by ~3% under
         the Laplace pressure 2 sigma / R ~ 2e5 Pa, which moves the metrics by well under an element. -->
    <Parameter name="Wave Speed Ceiling" type="double" value="40"/>
    <!-- Momentum Relumping (eq. 29): the nodal velocities re-lumped from the material points after each
         reconnection. It is what makes the seized contact of the particles and the substrate sticking (eqs. 29-31,
         docs/contact.md), and it keeps the nodes with their points: without it the molten particle's surface nodes
         drifted off their points and lost up to 97% of their lumped mass by 30 us, the nodal stable step fell from
         31 to 8 ns, and the thermal solve failed at such a node (T = 0 K) at 30.3 us (docs/main_job.md). It damps
         the flow like a PIC transfer: the largest node speed is ~0.3 m/s instead of 2-5 m/s. -->
    <Parameter name="Momentum Relumping" type="bool" value="true"/>
    <!-- Corrected Gradients: the default (true). With the plain LME gradients a uniform pressure pushes interior
         nodes (11-20% of p A, docs/mechanics.md); in the liquid, which has no shear stiffness, that drove nodes
         apart until one had lost most of its mass and the run stopped at 15 us (docs/main_job.md). -->
    <ParameterList name="Boundary Conditions">
      <!-- The substrate's bottom face is fixed. -->
      <ParameterList name="Base">
        <Parameter name="Components" type="string" value="xyz"/>
        <Parameter name="Box Lower" type="Array(double)" value="{-1, -1, -40.1e-6}"/>
        <Parameter name="Box Upper" type="Array(double)" value="{1, 1, -39.9e-6}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Tractions">
    <!-- sigma(T) = 1.53 N/m (the paper's Table 1) at the liquidus 1883 K, -2.6e-4 N/(m K) above it (the value this
         project's docs quote for Ti-6Al-4V [from memory, not checked against a measurement]). On liquid surface
         nodes only (the node's liquid fraction). Curvature Neighbourhood 13 um: about twice the particles' surface
         node spacing (6 um) and the smallest that gives every substrate surface node (10 um spacing, fewer
         neighbours on the box's edges) enough neighbours for the fit (12 um leaves 3 without). Nodes in contact
         (reached by another body's supports) carry no surface tension. -->
    <ParameterList name="surface tension">
      <Parameter name="Type" type="string" value="Surface Tension"/>
      <Parameter name="Surface Tension" type="double" value="1.53"/>
      <Parameter name="Surface Tension Temperature Coefficient" type="double" value="-2.6e-4"/>
      <Parameter name="Reference Temperature" type="double" value="1883"/>
      <Parameter name="Curvature Neighbourhood" type="double" value="13e-6"/>
    </ParameterList>
    <!-- Eq. 55 with lambda = L_v M / N_A from the evaporation flux's values (above): 0.54 x 101325 Pa at 3315 K.
         On nodes at or above the melting temperature 1883 K, as the paper applies it (below it the pressure is
         under 1 Pa anyway). -->
    <ParameterList name="recoil">
      <Parameter name="Type" type="string" value="Recoil Pressure"/>
      <Parameter name="Boiling Temperature" type="double" value="3315"/>
      <Parameter name="Latent Heat of Vaporization" type="double" value="8.88e6"/>
      <Parameter name="Molar Mass" type="double" value="0.0459"/>
      <Parameter name="Threshold Temperature" type="double" value="1883"/>
    </ParameterList>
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
       particles whose centre is within the beam radius of the track's axis. Measured on the moved configuration
       (current node and point positions; the depth below the substrate's initial top z = 0). -->
  <ParameterList name="Melt Pool">
    <Parameter name="Substrate Regions" type="Array(string)" value="{Substrate}"/>
    <Parameter name="Track Start" type="double" value="-40e-6"/>
    <Parameter name="Track End" type="double" value="40e-6"/>
    <Parameter name="Particle Box Lower" type="Array(double)" value="{-1, -50e-6, -1}"/>
    <Parameter name="Particle Box Upper" type="Array(double)" value="{1, 50e-6, 1}"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="laser_track_melt"/>
    <Parameter name="Overwrite" type="bool" value="true"/>
    <ParameterList name="fields">
      <Parameter name="Type" type="string" value="XDMF"/>
      <Parameter name="Time Interval" type="double" value="1e-5"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
