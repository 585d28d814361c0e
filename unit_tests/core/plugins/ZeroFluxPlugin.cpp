// A test plugin for the loader (unit_tests/bad_inputs): a heat flux that adds nothing. Built twice: as
// libhotm_test_plugin.so with this HOTM's interface stamp, and as libhotm_test_plugin_other_stamp.so with
// HOTM_INTERFACE_STAMP defined to another value, as a plugin built against other headers would carry.
#include <boundary/Hotm_HeatFlux.hpp>

namespace hotm_test {

class ZeroFlux : public hotm::HeatFlux {
 public:
  static hotm::ParameterSchema schema() { return hotm::ParameterSchema("Adds no heat (a test plugin)."); }
  explicit ZeroFlux(const Teuchos::ParameterList&) {}
  void addNodalHeat(const hotm::SurfaceState&, double*, double*) const override {}
};

}  // namespace hotm_test

HOTM_REGISTER(hotm::HeatFlux, hotm_test::ZeroFlux, "Test Zero Flux")
