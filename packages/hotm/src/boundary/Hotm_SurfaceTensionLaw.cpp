#include "boundary/Hotm_SurfaceTensionLaw.hpp"

#include <Teuchos_Array.hpp>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace hotm {

void SurfaceTensionLaw::addSchema(ParameterSchema& s) {
  s.addDouble("Surface Tension", "Surface tension coefficient sigma_0 at the Reference Temperature (linear law; give it "
              "or the table).", "N/m").nonNegative();
  s.addDouble("Surface Tension Temperature Coefficient", 0.0,
              "dsigma/dT of the linear law (negative for most liquid metals: -2.6e-4 for Ti-6Al-4V).", "N/(m K)");
  s.addDouble("Reference Temperature", 0.0, "Temperature T_ref at which the linear law's sigma is sigma_0.", "K").nonNegative();
  s.addDoubleArray("Surface Tension Temperatures", "Temperatures T_i of the table (strictly increasing).", "K");
  s.addDoubleArray("Surface Tension Values", "sigma(T_i) of the table (>= 0, as many as the temperatures).", "N/m");
}

SurfaceTensionLaw::SurfaceTensionLaw(const Teuchos::ParameterList& p, const InputContext& ctx) {
  const bool lin = p.isParameter("Surface Tension");
  const bool tab = p.isParameter("Surface Tension Temperatures") || p.isParameter("Surface Tension Values");
  if (lin == tab)
    throw InputError(ctx, "Surface Tension", lin ? "both the linear law and the table are given" : "no surface tension is given",
                     "either 'Surface Tension' (N/m, with optional 'Surface Tension Temperature Coefficient' and "
                     "'Reference Temperature') or 'Surface Tension Temperatures' (K) with 'Surface Tension Values' (N/m)");
  if (lin) {
    sigma0_ = p.get<double>("Surface Tension");
    slope_ = p.get<double>("Surface Tension Temperature Coefficient");
    tRef_ = p.get<double>("Reference Temperature");
    return;
  }
  if (p.get<double>("Surface Tension Temperature Coefficient") != 0)
    throw InputError(ctx, "Surface Tension Temperature Coefficient", "is given with a table",
                     "the coefficient belongs to the linear law; the table's slope is its own");
  for (const char* name : {"Surface Tension Temperatures", "Surface Tension Values"})
    if (!p.isParameter(name))
      throw InputError(ctx, name, "is missing", "the table needs both 'Surface Tension Temperatures' (K) and 'Surface Tension Values' (N/m)");
  const auto T = p.get<Teuchos::Array<double>>("Surface Tension Temperatures").toVector();
  const auto y = p.get<Teuchos::Array<double>>("Surface Tension Values").toVector();
  for (std::size_t i = 0; i < y.size(); ++i)
    if (!(y[i] >= 0))
      throw InputError(ctx, "Surface Tension Values", "entry " + std::to_string(i) + " is " + std::to_string(y[i]) + " N/m",
                       "surface tensions >= 0 (N/m)");
  try {
    table_ = std::make_unique<PropertyTable>(T, y);
  } catch (const std::invalid_argument& e) {
    throw InputError(ctx, "Surface Tension Temperatures", e.what(),
                     "strictly increasing temperatures (K), as many as 'Surface Tension Values'");
  }
}

double SurfaceTensionLaw::sigma(double T) const {
  if (table_) return table_->value(T);
  return std::max(0.0, sigma0_ + slope_ * (T - tRef_));
}

double SurfaceTensionLaw::derivative(double T) const {
  if (table_) return table_->derivative(T);
  return sigma0_ + slope_ * (T - tRef_) > 0 ? slope_ : 0.0;
}

double SurfaceTensionLaw::maxSigma() const {
  if (table_) return table_->maxValue();
  return slope_ == 0 ? sigma0_ : std::numeric_limits<double>::infinity();
}

}  // namespace hotm
