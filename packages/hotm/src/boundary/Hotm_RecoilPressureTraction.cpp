// Traction Type "Recoil Pressure" (paper eq. 55, Anisimov 1968): the vapour leaving a hot surface pushes it
// inwards with p_r = C p_amb exp(-(lambda / k_B) (1/T - 1/T_b)), C = 0.54, f_a = -p_r(T_a) b_a (b_a the current
// area vector). p_amb exp(...) is the saturation pressure through the boiling point (Clausius-Clapeyron), the same
// p_sat as the "Evaporation" heat flux when lambda = L_v M / N_A: give the recoil pressure the same 'Latent Heat of
// Vaporization', 'Molar Mass', 'Boiling Temperature' and 'Ambient Pressure' as that flux and the momentum and the
// heat the vapour carries come from one evaporation rate.
#include <cmath>

#include "boundary/Hotm_Traction.hpp"

namespace hotm {
namespace {

constexpr double kBoltzmann = 1.380649e-23;       // J/K, exact (SI 2019)
constexpr double kAvogadro = 6.02214076e23;       // 1/mol, exact (SI 2019)
constexpr double kElectronVolt = 1.602176634e-19;  // J, exact (SI 2019)

class RecoilPressureTraction : public Traction {
 public:
  static ParameterSchema schema() {
    ParameterSchema s("Vapour recoil pressure on the surface nodes at or above the Threshold Temperature (eq. 55): "
                      "p_r = C p_amb exp(-(lambda/k_B)(1/T - 1/T_b)) pushing inwards; lambda = 4.3 eV per atom by "
                      "default, or L_v M / N_A from the latent heat and molar mass (then the same saturation pressure "
                      "as the Evaporation heat flux).");
    s.addDouble("Boiling Temperature", "Boiling temperature T_b at the Ambient Pressure.", "K").isRequired().positive();
    s.addDouble("Ambient Pressure", 101325.0, "Pressure p_amb of the gas above the surface.", "Pa").positive();
    s.addDouble("Recoil Coefficient", 0.54, "C: the recoil pressure's share of the saturation pressure (Anisimov's 0.54 "
                "for strong evaporation into vacuum-like conditions).", "-").positive();
    s.addDouble("Evaporation Energy", 4.3 * kElectronVolt,
                "Evaporation energy lambda per atom (the paper's 4.3 eV = 6.889e-19 J); give it or the latent heat and "
                "molar mass.", "J").positive();
    s.addDouble("Latent Heat of Vaporization", "L_v: with the Molar Mass, lambda = L_v M / N_A (replaces the "
                "Evaporation Energy).", "J/kg").positive();
    s.addDouble("Molar Mass", "M of the vapour (with the Latent Heat of Vaporization).", "kg/mol").positive();
    s.addDouble("Threshold Temperature", 0.0, "The pressure acts on nodes at or above this temperature only.", "K").nonNegative();
    return s;
  }
  RecoilPressureTraction(const Teuchos::ParameterList& p, const InputContext& ctx)
      : boil_(p.get<double>("Boiling Temperature")), pAmb_(p.get<double>("Ambient Pressure")),
        coeff_(p.get<double>("Recoil Coefficient")), threshold_(p.get<double>("Threshold Temperature")) {
    const bool lv = p.isParameter("Latent Heat of Vaporization"), mm = p.isParameter("Molar Mass");
    if (lv != mm)
      throw InputError(ctx, lv ? "Molar Mass" : "Latent Heat of Vaporization", "is missing",
                       "both 'Latent Heat of Vaporization' (J/kg) and 'Molar Mass' (kg/mol), or neither (then "
                       "'Evaporation Energy', J per atom)");
    const double lambda = lv ? p.get<double>("Latent Heat of Vaporization") * p.get<double>("Molar Mass") / kAvogadro
                             : p.get<double>("Evaporation Energy");
    if (lv && p.get<double>("Evaporation Energy") != 4.3 * kElectronVolt)
      throw InputError(ctx, "Evaporation Energy", "is given together with the latent heat and molar mass",
                       "either 'Evaporation Energy' (J) or 'Latent Heat of Vaporization' with 'Molar Mass'");
    theta_ = lambda / kBoltzmann;
  }

  // The recoil pressure (Pa) at temperature T (K); 0 below the threshold.
  double pressure(double T) const {
    if (!(T > 0) || T < threshold_) return 0.0;
    return coeff_ * pAmb_ * std::exp(-theta_ * (1.0 / T - 1.0 / boil_));  // argument <= theta/T_b: no overflow
  }

  void addNodalForces(const SurfaceState& s, double* force) const override {
    if (s.count == 0) return;
    if (!s.temperature) throw Error(ExitCode::Internal, "the Recoil Pressure traction was called without temperatures");
    for (std::size_t i = 0; i < s.count; ++i) {
      const double p = pressure(s.temperature[i]);
      if (p == 0) continue;
      for (int q = 0; q < 3; ++q) force[3 * i + q] -= p * (s.areaVector ? s.areaVector[3 * i + q] : s.area[i] * s.normal[3 * i + q]);
    }
  }

 private:
  double boil_, pAmb_, coeff_, threshold_, theta_ = 0;
};

}  // namespace

HOTM_REGISTER(Traction, RecoilPressureTraction, "Recoil Pressure")

}  // namespace hotm
