<!-- Aluminium alloy 6061 for the "Stress Models" list (Type "Phase Aware"): copy the sublist into "Stress Models"
     and name it from a region's "Stress Model". Use it with the thermal set Al6061.xml: the liquid fraction that
     blends solid and liquid comes from that material (Melting Temperature 933 K, smoothing width 17.5 K).
     Units SI: Pa, K, 1/K, 1/s, Pa s.

     Sources
     [P]  The HOTM paper (shared/paper/hotm_pbf_ijnme2020.txt), Table 2: values as printed. Its Figure 12 curves are
          not in the text.
     [D]  Room-temperature data of 6061-T6 as tabulated in the ASM Handbook Vol. 2 (Properties and Selection:
          Nonferrous Alloys, 1990) and in the MatWeb / ASM Aerospace Specification Metals data sheet "Aluminum
          6061-T6": E = 68.9 GPa, nu = 0.33, shear modulus 26 GPa, tensile yield 276 MPa, ultimate 310 MPa, mean
          linear expansion 23.6 um/(m K) from 20 to 100 C and 25.2 um/(m K) from 20 to 300 C. [From memory of the
          data sheet; not re-checked against it in this session.]
     [A]  M. J. Assael et al., "Reference data for the density and viscosity of liquid aluminum and liquid iron",
          J. Phys. Chem. Ref. Data 35 (2006) 285: the viscosity of liquid aluminium near its melting point is about
          1.3 mPa s. [From memory; not checked against the paper; pure Al, not the alloy.]
     Modelling choices (no measurement behind them) are marked as such. The moduli are room-temperature constants:
     their temperature dependence (the paper's Figure 12) is not included; this is an open point. T6 is the
     temper of the data; a powder bed's as-atomised powder is softer (not modelled).
-->
<ParameterList name="Al6061">
  <Parameter name="Type" type="string" value="Phase Aware"/>
  <!-- K = E / (3 (1 - 2 nu)) = 68.9 GPa / (3 x 0.34) = 67.5 GPa from [D]; one constant for solid and liquid -->
  <Parameter name="Bulk Modulus" type="double" value="67.5e9"/>
  <!-- [D] nu = 0.33: mu = E / (2 (1 + nu)) = 25.9 GPa (26 GPa listed in [D]) -->
  <Parameter name="Poisson's Ratio" type="double" value="0.33"/>
  <!-- [D] mean coefficients from 20 C to 100 and 300 C (373.15, 573.15 K); constant outside (an extrapolation above
       573 K, where no value is cited here) -->
  <Parameter name="Thermal Expansion Coefficient Temperatures" type="Array(double)" value="{373.15, 573.15}"/>
  <Parameter name="Thermal Expansion Coefficient Values" type="Array(double)" value="{23.6e-6, 25.2e-6}"/>
  <Parameter name="Reference Temperature" type="double" value="293.15"/>
  <!-- [D] tensile yield 276 MPa (T6, room temperature) -->
  <Parameter name="Yield Stress" type="double" value="276.0e6"/>
  <!-- Modelling choice (a fit, not a measurement): with ep_0 = 0.01, n = 21 makes sigma_c reach the ultimate
       strength 310 MPa [D] at ep = 0.1 ((1 + 10)^(1/21) = 1.121, against 310/276 = 1.123). -->
  <Parameter name="Hardening Exponent" type="double" value="21"/>
  <Parameter name="Reference Plastic Strain" type="double" value="0.01"/>
  <!-- Modelling choice: linear softening (l = 1) from room temperature to the paper's melting temperature 933 K
       [P], where the flow stress vanishes (eq. 53). -->
  <Parameter name="Softening Exponent" type="double" value="1"/>
  <Parameter name="Softening Reference Temperature" type="double" value="293.15"/>
  <Parameter name="Softening Melting Temperature" type="double" value="933"/>
  <!-- Modelling choice [uncertain]: aluminium alloys are nearly rate insensitive at room temperature; m = 100
       with edot_0 = 1 1/s gives a factor 1.07 at 10^3 1/s and 1.15 at 10^6 1/s. No cited value behind it. -->
  <Parameter name="Reference Strain Rate" type="double" value="1"/>
  <Parameter name="Rate Sensitivity Exponent" type="double" value="100"/>
  <!-- [A] 1.3 mPa s (pure aluminium near its melting point), constant in T -->
  <Parameter name="Liquid Viscosity" type="double" value="1.3e-3"/>
</ParameterList>
