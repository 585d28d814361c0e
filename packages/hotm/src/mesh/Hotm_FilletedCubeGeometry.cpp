// Geometry Type "Filleted Cube": the rounded cube of the paper's sec. 4.1, meshed by Gmsh.
#include <Teuchos_Array.hpp>

#include <sstream>

#include "core/Hotm_Format.hpp"
#include "mesh/Hotm_GeometrySource.hpp"
#include "mesh/Hotm_GmshGenerator.hpp"

namespace hotm {
namespace {

std::string num(double v) { return formatNumber(v, 10); }

class FilletedCubeGeometry : public GeometrySource {
 public:
  static ParameterSchema schema() {
    ParameterSchema s("A cube with all 12 edges rounded (corners become sphere octants), meshed with tetrahedra of "
                      "uniform size by Gmsh; its tetrahedra form the region named after this sublist. With the "
                      "defaults it is the paper's 1 mm test body of volume 0.984 mm^3.");
    s.addDoubleArray("Center", {0.0, 0.0, 0.0}, "Centre of the cube: {x, y, z}.", "m").lengthAtLeast(3);
    s.addDouble("Edge Length", 1e-3, "Edge length a of the cube before rounding.", "m").positive();
    s.addDouble("Fillet Radius",
                "Radius r of the rounded edges, 0 <= r < a/2 (0: sharp cube). Default: " +
                    num(kPaperFilletRadiusOverEdge) + " a, which gives the volume " +
                    num(kPaperFilletedCubeVolumeFraction) + " a^3 (0.984 mm^3 for a = 1 mm; V = b^3 + 6 b^2 r + "
                    "3 pi b r^2 + 4/3 pi r^3, b = a - 2r).",
                "m")
        .nonNegative();
    s.addDouble("Element Size", "Target edge length of the tetrahedra (Gmsh Mesh.MeshSizeMin = MeshSizeMax).", "m")
        .isRequired()
        .positive();
    return s;
  }

  explicit FilletedCubeGeometry(const Teuchos::ParameterList& p)
      : center_(p.get<Teuchos::Array<double>>("Center").toVector()),
        edge_(p.get<double>("Edge Length")),
        fillet_(p.isParameter("Fillet Radius") ? p.get<double>("Fillet Radius") : kPaperFilletRadiusOverEdge * edge_),
        elementSize_(p.get<double>("Element Size")) {}

  TetMesh build(const std::string& regionName, const InputContext& ctx) const override {
    const auto c = threeVector(center_, ctx, "Center");
    if (!(fillet_ < 0.5 * edge_))
      throw InputError(ctx, "Fillet Radius",
                       "fillet radius " + num(fillet_) + " m is not below half the edge length (" + num(0.5 * edge_) + " m)",
                       "0 <= Fillet Radius < Edge Length / 2 (m)");
    checkElementCount(filletedCubeVolume(edge_, fillet_), elementSize_, ctx);
    return generateFilletedCube(c.data(), edge_, fillet_, elementSize_, regionName);
  }

 private:
  std::vector<double> center_;
  double edge_, fillet_, elementSize_;
};

}  // namespace
}  // namespace hotm

HOTM_REGISTER(hotm::GeometrySource, hotm::FilletedCubeGeometry, "Filleted Cube")
