// Every built-in Type is registered (a module dropped from the link fails here, not at run time), and the
// registry's create() validates with the module's schema.
#include <gtest/gtest.h>

#include <algorithm>

#include "boundary/Hotm_HeatFlux.hpp"
#include "boundary/Hotm_Traction.hpp"
#include "io/Hotm_Output.hpp"
#include "materials/Hotm_Material.hpp"
#include "materials/Hotm_StressModel.hpp"
#include "mesh/Hotm_GeometrySource.hpp"

namespace {

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(Registry, AllBuiltInTypesRegistered) {
  using hotm::Registry;
  EXPECT_EQ(sorted(Registry<hotm::GeometrySource>::instance().typeNames()),
            sorted({"Box", "Filleted Cube", "Gmsh File", "Powder Bed", "Sphere"}));
  EXPECT_EQ(sorted(Registry<hotm::Material>::instance().typeNames()),
            sorted({"Constant Properties", "Temperature Dependent"}));
  EXPECT_EQ(sorted(Registry<hotm::StressModel>::instance().typeNames()),
            sorted({"J2 Thermo Visco Plastic", "Newtonian Liquid", "Phase Aware", "Thermo Elastic"}));
  EXPECT_EQ(Registry<hotm::Traction>::instance().typeNames(), std::vector<std::string>({"Marangoni", "Recoil Pressure", "Surface Tension", "Uniform Pressure"}));
  EXPECT_EQ(sorted(Registry<hotm::HeatFlux>::instance().typeNames()),
            sorted({"Convection", "Evaporation", "Gaussian Laser", "Prescribed Flux", "Prescribed Temperature", "Radiation",
                    "Super-Gaussian Laser", "Uniform Flux", "Volumetric Source"}));
  EXPECT_EQ(sorted(Registry<hotm::Output>::instance().typeNames()), sorted({"Probes", "XDMF"}));
  EXPECT_EQ(hotm::RegistryBase::all().size(), 6u);
  EXPECT_TRUE(hotm::RegistryBase::registrationErrors().empty());
}

TEST(Registry, EveryParameterHasDocAndUnitOrType) {
  for (const hotm::RegistryBase* r : hotm::RegistryBase::all())
    for (const hotm::RegistryEntry* e : r->entries()) {
      const hotm::ParameterSchema s = r->fullSchema(*e);
      EXPECT_FALSE(s.description().empty()) << r->kind() << " " << e->type;
      for (const auto& p : s.params()) {
        EXPECT_FALSE(p.doc.empty()) << e->type << ": " << p.name;
        if (p.type == hotm::ParamType::Double || p.type == hotm::ParamType::DoubleArray) {
          EXPECT_FALSE(p.unit.empty()) << e->type << ": " << p.name << " has no unit";
        }
      }
    }
}

TEST(Registry, CreateValidatesAndBuilds) {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Constant Properties"));
  p.set("Density", 4430.0);
  p.set("Specific Heat", 546.0);
  p.set("Thermal Conductivity", 6.7);
  auto m = hotm::Registry<hotm::Material>::instance().create(p, {"f.xml", {"HOTM", "Materials", "Ti"}});
  EXPECT_DOUBLE_EQ(m->referenceDensity(), 4430.0);
  EXPECT_DOUBLE_EQ(p.get<double>("Melting Temperature"), 0.0);  // default filled

  Teuchos::ParameterList bad = p;
  bad.set("Type", std::string("Constant Propertie"));
  try {
    hotm::Registry<hotm::Material>::instance().create(bad, {"f.xml", {"HOTM", "Materials", "Ti"}});
    FAIL() << "unknown Type accepted";
  } catch (const hotm::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown Material Type 'Constant Propertie'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'Constant Properties'"), std::string::npos) << m;
    EXPECT_NE(m.find("HOTM -> Materials -> Ti"), std::string::npos) << m;
    EXPECT_EQ(e.code(), hotm::ExitCode::Input);
  }
}

TEST(Registry, UniformPressureAndFluxActOnAreas) {
  // Two surface nodes of a flat face (normal +z, areas 2 and 3 m^2).
  const double x[6] = {0, 0, 0, 1, 0, 0}, n[6] = {0, 0, 1, 0, 0, 1}, a[2] = {2, 3};
  hotm::SurfaceState s;
  s.count = 2;
  s.position = x;
  s.normal = n;
  s.area = a;
  Teuchos::ParameterList tp;
  tp.set("Type", std::string("Uniform Pressure"));
  tp.set("Pressure", 10.0);
  auto tr = hotm::Registry<hotm::Traction>::instance().create(tp, {"", {"T"}});
  double f[6] = {0, 0, 0, 0, 0, 0};
  tr->addNodalForces(s, f);
  EXPECT_DOUBLE_EQ(f[2], -20.0);
  EXPECT_DOUBLE_EQ(f[5], -30.0);
  Teuchos::ParameterList hp;
  hp.set("Type", std::string("Uniform Flux"));
  hp.set("Flux", 1e6);
  auto hf = hotm::Registry<hotm::HeatFlux>::instance().create(hp, {"", {"H"}});
  double q[2] = {0, 0}, dq[2] = {0, 0};
  hf->addNodalHeat(s, q, dq);
  EXPECT_DOUBLE_EQ(q[0] + q[1], 5e6);
}

}  // namespace
