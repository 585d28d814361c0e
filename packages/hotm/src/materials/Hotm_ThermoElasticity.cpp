#include "materials/Hotm_ThermoElasticity.hpp"

#include <stdexcept>

#include "materials/Hotm_PropertyForms.hpp"

namespace hotm {
namespace {

// A property through readProperty, its errors as InputErrors naming the property.
std::optional<PropertyTable> property(const Teuchos::ParameterList& p, const std::string& name, bool required,
                                      const InputContext& ctx, PropertyRange range) {
  try {
    return readProperty(p, name, required, ctx, range);
  } catch (const std::invalid_argument& e) {
    throw InputError(ctx, name, e.what(),
                     "exactly one of '" + name + "' (a constant), '" + name + " Temperatures' with '" + name +
                         " Values' (a table), or '" + name + " File' (a CSV file)");
  }
}

}  // namespace

void ThermoElasticity::addSchema(ParameterSchema& s, bool shear) {
  addPropertyForms(s, "Bulk Modulus",
                   "bulk modulus K(T) of eqs. 40 and 50 (the tangent of the mean stress with respect to J at the "
                   "stress-free state)",
                   "Pa", true);
  if (shear) {
    addPropertyForms(s, "Shear Modulus",
                     "shear modulus mu(T) of eqs. 40 and 49 (or give 'Poisson's Ratio' instead)", "Pa", false);
    s.addDouble("Poisson's Ratio",
                "Poisson's ratio nu, constant in T; the shear modulus is then mu(T) = 3 K(T) (1 - 2 nu) / "
                "(2 (1 + nu)). Give either it or a 'Shear Modulus' form.",
                "-")
        .greaterThan(-1.0)
        .lessThan(0.5);
  }
  addPropertyForms(s, "Thermal Expansion Coefficient",
                   "mean (secant) linear thermal expansion coefficient alpha(T) from 'Reference Temperature': a "
                   "free body at T is stretched by 1 + alpha(T) (T - T_ref) in every direction (none: no thermal "
                   "expansion)",
                   "1/K", false, PropertyRange::NonNegative);
  s.addDouble("Reference Temperature", 293.15,
              "Temperature T_ref at which the reference configuration is stress-free (the T_0 of dT = T - T_0 in "
              "eqs. 40 and 50).",
              "K")
      .positive();
}

ThermoElasticity::ThermoElasticity(const Teuchos::ParameterList& p, const InputContext& ctx, bool shear)
    : bulk_(*property(p, "Bulk Modulus", true, ctx, PropertyRange::Positive)),
      expansion_(property(p, "Thermal Expansion Coefficient", false, ctx, PropertyRange::NonNegative)),
      reference_(p.get<double>("Reference Temperature")) {
  if (!shear) return;
  shear_ = property(p, "Shear Modulus", false, ctx, PropertyRange::Positive);
  hasPoisson_ = p.isParameter("Poisson's Ratio");
  if (hasPoisson_) poisson_ = p.get<double>("Poisson's Ratio");
  if (shear_ && hasPoisson_)
    throw InputError(ctx, "Poisson's Ratio", "given together with a 'Shear Modulus' form",
                     "either 'Poisson's Ratio' (-1 < nu < 0.5) or a 'Shear Modulus' form, not both");
  if (!shear_ && !hasPoisson_)
    throw InputError(ctx, "Shear Modulus", "missing: the model needs a shear modulus",
                     "'Shear Modulus' (a constant, a table or a file, > 0) or 'Poisson's Ratio' (-1 < nu < 0.5)");
  // K > 0 and mu > 0 at every table point imply -1 < nu < 0.5 everywhere (the interpolants are positive); the
  // file form's values are checked by readProperty, the XML forms by the schema.
}

}  // namespace hotm
