// Material Type "Temperature Dependent": constant density, temperature-dependent specific heat and conductivity
// (constants, XML tables or CSV files; materials/Hotm_PropertyTable.hpp), and latent heat of fusion by the apparent
// heat capacity method of the paper (eqs. 42-44), with the prefactor of eq. 44 corrected to 1/(sqrt(2 pi) sigma):
//
//   f_l(T)   = 1/2 [1 + erf((T - Tm) / (sqrt(2) sigma))]                        (eq. 43, the paper's alpha)
//   c(T)     = c_s(T) [1 - f_l(T)] + c_l(T) f_l(T)                               (c_l = c_s if no liquid value)
//   c_app(T) = c(T) + L / (sqrt(2 pi) sigma) exp(-(T - Tm)^2 / (2 sigma^2))      (eq. 42 per unit mass, 44)
//   e(T)     = int_{T_ref}^{T} c dT' + L f_l(T),  T_ref = 293.15 K               (de/dT = c_app exactly)
//
// e(T) is evaluated in closed form (the exact table integral, plus erf terms for the blend), so the thermal step's
// enthalpy differences carry no quadrature error and apparentHeatCapacity() is its exact derivative.
#include <Teuchos_Array.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "materials/Hotm_Material.hpp"
#include "materials/Hotm_PropertyForms.hpp"
#include "materials/Hotm_PropertyTable.hpp"

namespace hotm {
namespace {

constexpr double kEnthalpyReference = 293.15;  // K: e(T) is the heat taken up per kg from room temperature
constexpr double kPi = 3.14159265358979323846;
const double kSqrt2 = std::sqrt(2.0);
const double kSqrt2Pi = std::sqrt(2.0 * kPi);

std::string fmt(double v) { return numberText(v); }

// In u = T - Tm: Phi(u) = f_l is the normal CDF of standard deviation s, phi(u) = exp(-u^2/(2 s^2)) / (sqrt(2 pi) s)
// its density; antiPhi and antiUPhi are antiderivatives of Phi(u) and of u Phi(u) (differentiate to check).
double normalCdf(double u, double s) { return 0.5 * std::erfc(-u / (kSqrt2 * s)); }
double normalPdf(double u, double s) { return std::exp(-0.5 * (u / s) * (u / s)) / (kSqrt2Pi * s); }
double antiPhi(double u, double s) { return u * normalCdf(u, s) + s * s * normalPdf(u, s); }
double antiUPhi(double u, double s) {
  return 0.5 * (u * u - s * s) * normalCdf(u, s) + 0.5 * s * s * u * normalPdf(u, s);
}

class PhaseChangeMaterial : public Material {
 public:
  static ParameterSchema schema() {
    ParameterSchema s(
        "A material with temperature-dependent specific heat and conductivity and latent heat of fusion by the "
        "apparent heat capacity (paper eqs. 42-44, prefactor of eq. 44 read as 1/(sqrt(2 pi) sigma)): liquid "
        "fraction f_l = 1/2 [1 + erf((T - Tm)/(sqrt(2) sigma))], c_app = c(T) + L/(sqrt(2 pi) sigma) "
        "exp(-(T - Tm)^2/(2 sigma^2)), with c = c_s (1 - f_l) + c_l f_l when a liquid specific heat is given (as in "
        "eq. 42) and the conductivity blended the same way. The specific enthalpy e(T) = integral of c from 293.15 K "
        "+ L f_l(T) is exact (closed form), and c_app is its derivative. A material point is liquid in the phase "
        "field for T >= Tm. Each property is a constant, an XML table or a CSV file: piecewise linear in T, constant "
        "outside the table.");
    s.addDouble("Density", "Mass density in the reference configuration (constant: the paper's formulation).", "kg/m^3")
        .isRequired()
        .positive();
    addPropertyForms(s, "Specific Heat",
                     "specific heat capacity at constant pressure (of the solid, when 'Liquid Specific Heat' is "
                     "given; of every phase otherwise)",
                     "J/(kg K)", true);
    addPropertyForms(s, "Thermal Conductivity",
                     "thermal conductivity (of the solid, when 'Liquid Thermal Conductivity' is given; of every "
                     "phase otherwise)",
                     "W/(m K)", true);
    addPropertyForms(s, "Liquid Specific Heat",
                     "specific heat capacity of the liquid (C_phase2 of eq. 42), blended with the solid's by the "
                     "liquid fraction",
                     "J/(kg K)", false);
    addPropertyForms(s, "Liquid Thermal Conductivity",
                     "thermal conductivity of the liquid, blended with the solid's by the liquid fraction",
                     "W/(m K)", false);
    s.addDouble("Latent Heat", "Latent heat of fusion L, released over the smoothed melting range.", "J/kg")
        .isRequired()
        .nonNegative();
    s.addDouble("Melting Temperature",
                "Phase-transition temperature Tm (the paper's T_p; its tables print the liquidus for Ti-6Al-4V): "
                "centre of the smoothed latent heat (f_l = 1/2 there), and the temperature from which a material "
                "point counts as liquid in the phase field.",
                "K")
        .isRequired()
        .positive();
    s.addDouble("Melting Smoothing Width",
                "Standard deviation sigma of the smoothed transition (eq. 43): 95.45% of L is taken up within "
                "Tm +/- 2 sigma, 99.73% within +/- 3 sigma. Keep several time steps' temperature change inside it.",
                "K")
        .isRequired()
        .positive();
    s.addDouble("Boiling Temperature",
                "Boiling temperature T_b for the recoil pressure (eq. 55); stored for the recoil-pressure model, "
                "not used by the thermal properties (optional; must exceed the melting temperature).",
                "K")
        .positive();
    return s;
  }

  PhaseChangeMaterial(const Teuchos::ParameterList& p, const InputContext& ctx)
      : density_(p.get<double>("Density")),
        latent_(p.get<double>("Latent Heat")),
        melting_(p.get<double>("Melting Temperature")),
        sigma_(p.get<double>("Melting Smoothing Width")),
        boiling_(p.isParameter("Boiling Temperature") ? p.get<double>("Boiling Temperature") : 0.0),
        cSolid_(*readProperty(p, "Specific Heat", true, ctx)),
        kSolid_(*readProperty(p, "Thermal Conductivity", true, ctx)),
        cLiquid_(readProperty(p, "Liquid Specific Heat", false, ctx)),
        kLiquid_(readProperty(p, "Liquid Thermal Conductivity", false, ctx)) {
    if (boiling_ > 0 && !(boiling_ > melting_))
      throw std::invalid_argument("'Boiling Temperature' (" + fmt(boiling_) +
                                  " K) must exceed 'Melting Temperature' (" + fmt(melting_) + " K)");
    if (cLiquid_) buildBlend();
    referenceBlend_ = blendIntegral(kEnthalpyReference);
  }

  double referenceDensity() const override { return density_; }
  double meltingTemperature() const override { return melting_; }
  // Temperature of the onset of boiling (K); 0 if not given. Not in the Material interface yet.
  double boilingTemperature() const { return boiling_; }

  double liquidFraction(double T) const override { return normalCdf(T - melting_, sigma_); }
  // f_l < 3.2e-5 below Tm - 4 sigma: the solid's side of the smoothed interval.
  double solidusTemperature() const override { return melting_ - 4.0 * sigma_; }

  double specificHeat(double T) const override {
    const double cs = cSolid_.value(T);
    return cLiquid_ ? cs + (cLiquid_->value(T) - cs) * liquidFraction(T) : cs;
  }
  double conductivity(double T) const override {
    const double ks = kSolid_.value(T);
    return kLiquid_ ? ks + (kLiquid_->value(T) - ks) * liquidFraction(T) : ks;
  }
  double apparentHeatCapacity(double T) const override {
    return specificHeat(T) + latent_ * normalPdf(T - melting_, sigma_);
  }
  double enthalpy(double T) const override {
    return cSolid_.integral(kEnthalpyReference, T) + (blendIntegral(T) - referenceBlend_) + latent_ * liquidFraction(T);
  }

 private:
  // The liquid correction of the sensible enthalpy, integral of (c_l - c_s) f_l dT. c_l - c_s is piecewise linear
  // on the merged table points (constant outside), and on each piece the integral of (a + b u) Phi(u) has the
  // closed form a antiPhi(u) + b antiUPhi(u). blendKnots_ holds the merged points and blendCumulative_ the
  // integral from the first of them to each.
  double difference(double T) const { return cLiquid_->value(T) - cSolid_.value(T); }
  double pieceIntegral(double T0, double T1, double slope) const {
    // (c_l - c_s)(T) = a + slope (T - Tm) on [T0, T1]
    const double u0 = T0 - melting_, u1 = T1 - melting_;
    const double a = difference(T0) - slope * u0;
    return a * (antiPhi(u1, sigma_) - antiPhi(u0, sigma_)) + slope * (antiUPhi(u1, sigma_) - antiUPhi(u0, sigma_));
  }
  double slopeBetween(std::size_t i) const {
    return (difference(blendKnots_[i + 1]) - difference(blendKnots_[i])) / (blendKnots_[i + 1] - blendKnots_[i]);
  }
  void buildBlend() {
    blendKnots_ = cSolid_.temperatures();
    blendKnots_.insert(blendKnots_.end(), cLiquid_->temperatures().begin(), cLiquid_->temperatures().end());
    std::sort(blendKnots_.begin(), blendKnots_.end());
    blendKnots_.erase(std::unique(blendKnots_.begin(), blendKnots_.end()), blendKnots_.end());
    blendCumulative_.assign(blendKnots_.size(), 0.0);
    for (std::size_t i = 0; i + 1 < blendKnots_.size(); ++i)
      blendCumulative_[i + 1] =
          blendCumulative_[i] + pieceIntegral(blendKnots_[i], blendKnots_[i + 1], slopeBetween(i));
  }
  // Integral of (c_l - c_s) f_l from the first merged point to T (0 without a liquid specific heat).
  double blendIntegral(double T) const {
    if (!cLiquid_) return 0.0;
    const std::size_t n = blendKnots_.size();
    const auto p = std::size_t(std::upper_bound(blendKnots_.begin(), blendKnots_.end(), T) - blendKnots_.begin());
    if (p == 0) return -pieceIntegral(T, blendKnots_.front(), 0.0);  // constant below the tables
    if (p == n) return blendCumulative_.back() + pieceIntegral(blendKnots_.back(), T, 0.0);  // and above
    return blendCumulative_[p - 1] + pieceIntegral(blendKnots_[p - 1], T, slopeBetween(p - 1));
  }

  double density_, latent_, melting_, sigma_, boiling_;
  PropertyTable cSolid_, kSolid_;
  std::optional<PropertyTable> cLiquid_, kLiquid_;
  std::vector<double> blendKnots_, blendCumulative_;
  double referenceBlend_ = 0.0;
};

}  // namespace

HOTM_REGISTER(Material, PhaseChangeMaterial, "Temperature Dependent")

}  // namespace hotm
