#pragma once
// The surface tension coefficient sigma(T) (N/m) shared by the "Surface Tension" and "Marangoni" tractions:
// either a linear law sigma = max(0, sigma_0 + dsigma/dT (T - T_ref)) or a table (T_i, sigma_i) interpolated
// linearly and held constant outside it (materials/Hotm_PropertyTable). sigma never goes negative.
#include <Teuchos_ParameterList.hpp>

#include <memory>

#include "core/Hotm_Error.hpp"
#include "core/Hotm_ParameterSchema.hpp"
#include "materials/Hotm_PropertyTable.hpp"

namespace hotm {

class SurfaceTensionLaw {
 public:
  static void addSchema(ParameterSchema& s);
  // Throws InputError: neither or both of the constant and the table, a table whose temperatures do not
  // increase, negative values.
  SurfaceTensionLaw(const Teuchos::ParameterList& p, const InputContext& ctx);
  double sigma(double T) const;        // N/m
  double derivative(double T) const;   // dsigma/dT (N/(m K))
  double maxSigma() const;             // the largest sigma the law takes (N/m)

 private:
  std::unique_ptr<PropertyTable> table_;
  double sigma0_ = 0, slope_ = 0, tRef_ = 0;
};

}  // namespace hotm
