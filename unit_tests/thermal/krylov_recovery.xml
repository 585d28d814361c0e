<!-- Krylov failures the adaptive time-step control recovers from: GMRES (the automatic choice with the default
     integration correction) is allowed 12 iterations, a full step of 1e-4 s needs more and half of it fewer, so the control halves the failed steps and lets them grow again; the run must
     finish, with the failures in run.log, and conserve energy (run_energy.sh). -->
<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="Block">
      <Parameter name="Type" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{1e-4, 1e-4, 1e-4}"/>
      <Parameter name="Element Size" type="double" value="3e-5"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="Steel">
      <Parameter name="Type" type="string" value="Constant Properties"/>
      <Parameter name="Density" type="double" value="8000"/>
      <Parameter name="Specific Heat" type="double" value="500"/>
      <Parameter name="Thermal Conductivity" type="double" value="20"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="Block"><Parameter name="Material" type="string" value="Steel"/></ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="Final Time" type="double" value="1e-3"/>
    <Parameter name="Time Step" type="double" value="1e-4"/>
    <Parameter name="Adaptive" type="bool" value="true"/>
    <Parameter name="Minimum Time Step" type="double" value="1e-6"/>
  </ParameterList>
  <ParameterList name="Thermal Solver">
    <ParameterList name="Linear Solver">
      <ParameterList name="Solver Parameters"><Parameter name="Maximum Iterations" type="int" value="12"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Heat Fluxes">
    <ParameterList name="Laser">
      <Parameter name="Type" type="string" value="Gaussian Laser"/>
      <Parameter name="Power" type="double" value="0.1"/>
      <Parameter name="Absorptivity" type="double" value="0.3"/>
      <Parameter name="Beam Radius" type="double" value="3e-5"/>
      <Parameter name="Path Type" type="string" value="Stationary"/>
      <Parameter name="Path Points" type="Array(double)" value="{5e-5, 5e-5, 1e-4}"/>
      <Parameter name="Dwell Time" type="double" value="1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="krylov_recovery_run"/>
    <ParameterList name="fields">
      <Parameter name="Type" type="string" value="XDMF"/>
      <Parameter name="Step Interval" type="int" value="1"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
