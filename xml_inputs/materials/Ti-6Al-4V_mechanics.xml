<!-- Ti-6Al-4V for the "Stress Models" list (Type "Phase Aware"): copy the sublist into "Stress Models" and name it
     from a region's "Stress Model". Use it with the thermal set Ti-6Al-4V.xml: the liquid fraction that blends
     solid and liquid comes from that material (Melting Temperature 1883 K, smoothing width 12.5 K).
     Units SI: Pa, K, 1/K, 1/s, Pa s.

     Sources
     [P]  The HOTM paper (shared/paper/hotm_pbf_ijnme2020.txt), Table 1 and sec. 3.4: values as printed. Its
          Figure 7 curves (bulk and shear modulus from its ref. 74, viscosity from ref. 75) are not in the text.
     [M]  Room-temperature data of annealed Ti-6Al-4V (Grade 5) as tabulated in the ASM Materials Properties
          Handbook: Titanium Alloys (Boyer, Welsch, Collings, 1994) and in the MatWeb / ASM Aerospace Specification
          Metals data sheet "Titanium Ti-6Al-4V (Grade 5), Annealed": E = 113.8 GPa, nu = 0.342, shear modulus
          44 GPa, tensile yield 880 MPa, ultimate 950 MPa, mean linear expansion 8.6, 9.2, 9.7 um/(m K) from 20 C
          to 100, 315 and 650 C. [From memory of the data sheet; not re-checked against it in this session.]
     [L]  D. R. Lesuer, "Experimental investigations of material models for Ti-6Al-4V titanium and 2024-T3
          aluminum", LLNL report DOT/FAA/AR-00/25 (2000): Johnson-Cook rate constant C = 0.014 (reference rate
          1 1/s). [From memory; not checked against the report.]
     Modelling choices (no measurement behind them) are marked as such. The moduli are room-temperature constants:
     their temperature dependence (the paper's Figure 7A) is not included; this is an open point.
-->
<ParameterList name="Ti-6Al-4V">
  <Parameter name="Type" type="string" value="Phase Aware"/>
  <!-- K = E / (3 (1 - 2 nu)) = 113.8 GPa / (3 x 0.316) = 120.0 GPa from [M]; one constant for solid and liquid
       (sec. 3.4: "a large bulk modulus" for the nearly incompressible liquid). -->
  <Parameter name="Bulk Modulus" type="double" value="120.0e9"/>
  <!-- [M] nu = 0.342: mu = 3K (1 - 2 nu) / (2 (1 + nu)) = E / (2 (1 + nu)) = 42.4 GPa ([M] lists 44 GPa, not
       quite consistent with its own E and nu) -->
  <Parameter name="Poisson's Ratio" type="double" value="0.342"/>
  <!-- [M] mean coefficients from 20 C to 100, 315, 650 C (373.15, 588.15, 923.15 K); constant outside (an
       extrapolation above 923 K, where no value is cited here) -->
  <Parameter name="Thermal Expansion Coefficient Temperatures" type="Array(double)" value="{373.15, 588.15, 923.15}"/>
  <Parameter name="Thermal Expansion Coefficient Values" type="Array(double)" value="{8.6e-6, 9.2e-6, 9.7e-6}"/>
  <!-- 20 C: the reference of the coefficients [M] -->
  <Parameter name="Reference Temperature" type="double" value="293.15"/>
  <!-- [M] tensile yield 880 MPa (annealed, room temperature) -->
  <Parameter name="Yield Stress" type="double" value="880.0e6"/>
  <!-- Modelling choice (a fit, not a measurement): with ep_0 = 0.01, n = 31 makes sigma_c reach the ultimate
       strength 950 MPa [M] at ep = 0.1 ((1 + 10)^(1/31) = 1.080 = 950/880). -->
  <Parameter name="Hardening Exponent" type="double" value="31"/>
  <Parameter name="Reference Plastic Strain" type="double" value="0.01"/>
  <!-- Modelling choice: linear softening (l = 1) from room temperature to the paper's melting (liquidus)
       temperature 1883 K [P], where the flow stress vanishes (eq. 53). -->
  <Parameter name="Softening Exponent" type="double" value="1"/>
  <Parameter name="Softening Reference Temperature" type="double" value="293.15"/>
  <Parameter name="Softening Melting Temperature" type="double" value="1883"/>
  <!-- Derived from [L]: m = 75 with edot_0 = 1 1/s matches the Johnson-Cook factor 1 + 0.014 ln(edot/edot_0) at
       10^3 1/s (1.097) and stays within 1% of it up to 10^6 1/s (1.203 against 1.193). -->
  <Parameter name="Reference Strain Rate" type="double" value="1"/>
  <Parameter name="Rate Sensitivity Exponent" type="double" value="75"/>
  <!-- 4 mPa s: the order of the viscosity of liquid titanium alloys near the liquidus (3-5 mPa s is the range used
       in melt-pool models) [uncertain: from memory, not checked against a measurement; the paper's ref. 75 curve
       is not in the text]. Constant in T. -->
  <Parameter name="Liquid Viscosity" type="double" value="4.0e-3"/>
</ParameterList>
