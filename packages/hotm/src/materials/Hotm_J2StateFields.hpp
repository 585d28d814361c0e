#pragma once
// The internal variables of the plastic stress models ("J2 Thermo Visco Plastic", "Phase Aware"): one name each,
// so that a run mixing the two writes one field.
#include <vector>

#include "core/Hotm_PointFields.hpp"

namespace hotm {

inline std::vector<PointFieldSpec> j2StateFields() {
  PointFieldSpec fp;
  fp.name = "plastic_deformation_gradient";
  fp.components = 9;
  fp.initial = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  fp.unit = "-";
  fp.doc = "plastic deformation gradient Fp of F = Fe Fp (eq. 36), row-major, det Fp = 1";
  PointFieldSpec ep;
  ep.name = "equivalent_plastic_strain";
  ep.components = 1;
  ep.initial = {0.0};
  ep.unit = "-";
  ep.doc = "equivalent (accumulated) plastic strain of eqs. 38 and 53";
  return {fp, ep};
}

}  // namespace hotm
