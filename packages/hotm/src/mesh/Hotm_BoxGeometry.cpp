// Geometry Type "Box": an axis-aligned box meshed by Gmsh, with uniform element size or graded by "Refinements"
// (fine near faces, planes or lines, growing away from them; Hotm_MeshSizeField.hpp).
#include <Teuchos_Array.hpp>

#include <cmath>
#include <sstream>

#include "core/Hotm_Format.hpp"
#include "mesh/Hotm_GeometrySource.hpp"
#include "mesh/Hotm_GmshGenerator.hpp"
#include "mesh/Hotm_MeshQuality.hpp"
#include "mesh/Hotm_MeshSizeField.hpp"

namespace hotm {
namespace {

std::string num(double v) { return formatNumber(v, 6); }

std::shared_ptr<const ParameterSchema> refinementSchema() {
  auto s = std::make_shared<ParameterSchema>(
      "One size refinement: the element size is 'Fine Size' on the target, stays so up to 'Fine Distance' from it "
      "and grows beyond by the factor 'Growth Rate' from one element to the next (h = Fine Size + (Growth Rate - 1) "
      "(d - Fine Distance)), up to the box's 'Element Size'.");
  s->addString("Target", "What is refined: 'Face' (a face of the box), 'Plane' (through Point, normal Direction) "
               "or 'Line' (through Point along Direction).").isRequired().oneOf({"Face", "Plane", "Line"});
  s->addString("Face", "For Target 'Face': the face, 'x-', 'x+', 'y-', 'y+', 'z-' or 'z+' (z+ is the top, "
               "z = Upper Corner z).").oneOf({"x-", "x+", "y-", "y+", "z-", "z+"});
  s->addDoubleArray("Point", "For Target 'Plane' or 'Line': a point on it: {x, y, z}.", "m").lengthAtLeast(3);
  s->addDoubleArray("Direction", "For Target 'Plane': its normal; for 'Line': its direction: {x, y, z}, any "
                    "non-zero length.", "-").lengthAtLeast(3);
  s->addDouble("Fine Size", "Element size on the target; below the box's Element Size.", "m").isRequired().positive();
  s->addDouble("Fine Distance", 0.0, "Distance from the target up to which the size stays Fine Size.", "m").nonNegative();
  s->addDouble("Growth Rate", 1.3, "Size ratio of neighbouring elements away from the target (> 1).", "-").greaterThan(1.0);
  return s;
}

struct RefinementInput {
  std::string name, target, face;
  std::vector<double> point, direction;
  double fineSize, fineDistance, growthRate;
};

class BoxGeometry : public GeometrySource {
 public:
  static ParameterSchema schema() {
    ParameterSchema s("An axis-aligned box [Lower Corner, Upper Corner] meshed with tetrahedra by Gmsh, of uniform "
                      "size or graded by Refinements (docs/powder_bed_meshing.md); its tetrahedra form the region named "
                      "after this sublist. The run log prints its tetrahedra, nodes and worst element quality.");
    s.addDoubleArray("Lower Corner", "Corner with the smallest x, y and z: {x, y, z}.", "m").isRequired().lengthAtLeast(3);
    s.addDoubleArray("Upper Corner", "Corner with the largest x, y and z: {x, y, z}; larger than Lower Corner in "
                     "every direction.", "m").isRequired().lengthAtLeast(3);
    s.addDouble("Element Size", "Target edge length of the tetrahedra; with Refinements, the size far from them "
                "(the maximum).", "m")
        .isRequired()
        .positive();
    auto refinements = std::make_shared<ParameterSchema>(
        "Size refinements (none: uniform Element Size); where several apply, the smallest size wins.");
    refinements->allowNamedSublists("Each sublist (any name) is one refinement.", refinementSchema());
    s.addSublist("Refinements", refinements);
    return s;
  }

  explicit BoxGeometry(const Teuchos::ParameterList& p)
      : lower_(p.get<Teuchos::Array<double>>("Lower Corner").toVector()),
        upper_(p.get<Teuchos::Array<double>>("Upper Corner").toVector()),
        elementSize_(p.get<double>("Element Size")) {
    if (!p.isSublist("Refinements")) return;
    const Teuchos::ParameterList& list = p.sublist("Refinements");
    for (auto it = list.begin(); it != list.end(); ++it) {
      const Teuchos::ParameterList& r = list.sublist(list.name(it));
      RefinementInput in;
      in.name = list.name(it);
      in.target = r.get<std::string>("Target");
      if (r.isParameter("Face")) in.face = r.get<std::string>("Face");
      if (r.isParameter("Point")) in.point = r.get<Teuchos::Array<double>>("Point").toVector();
      if (r.isParameter("Direction")) in.direction = r.get<Teuchos::Array<double>>("Direction").toVector();
      in.fineSize = r.get<double>("Fine Size");
      in.fineDistance = r.get<double>("Fine Distance");
      in.growthRate = r.get<double>("Growth Rate");
      refinements_.push_back(in);
    }
  }

  TetMesh build(const std::string& regionName, const InputContext& ctx) const override {
    const auto lo = threeVector(lower_, ctx, "Lower Corner");
    const auto hi = threeVector(upper_, ctx, "Upper Corner");
    double volume = 1;
    for (int k = 0; k < 3; ++k) {
      if (!(hi[k] > lo[k]))
        throw InputError(ctx, "Upper Corner",
                         "entry " + std::to_string(k) + " (" + std::to_string(hi[k]) + ") is not larger than the same "
                             "entry of Lower Corner (" + std::to_string(lo[k]) + ")",
                         "Upper Corner > Lower Corner in x, y and z (m)");
      volume *= hi[k] - lo[k];
    }
    GradedSize sizes;
    sizes.maxSize = elementSize_;
    for (const auto& in : refinements_) sizes.refinements.push_back(refinement(in, lo, hi, ctx.child("Refinements").child(in.name)));
    if (sizes.refinements.empty()) {
      checkElementCount(volume, elementSize_, ctx);
    } else {
      const double n = estimatedTetCount(sizes, lo.data(), hi.data());
      if (n > kMaxGeneratedTets)
        throw InputError(ctx.child("Refinements"), "",
                         "the graded sizes would create about " + num(n) + " tetrahedra (limit " + num(kMaxGeneratedTets) + ")",
                         "larger Fine Size, Fine Distance or Growth Rate; for larger meshes generate a mesh file with "
                         "gmsh and use Type 'Gmsh File'");
    }
    TetMesh mesh = generateBox(lo.data(), hi.data(), sizes, regionName);
    mesh.report.push_back("Box, " + std::string(sizes.refinements.empty() ? "uniform" : "graded") + " sizes " +
                          num(smallestSize(sizes)) + ".." + num(sizes.maxSize) + " m: " +
                          meshSummary(mesh, meshQuality(mesh)));
    return mesh;
  }

 private:
  SizeRefinement refinement(const RefinementInput& in, const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                            const InputContext& ctx) const {
    SizeRefinement r;
    r.fineSize = in.fineSize;
    r.fineDistance = in.fineDistance;
    r.growthRate = in.growthRate;
    if (!(in.fineSize < elementSize_))
      throw InputError(ctx, "Fine Size",
                       "fine size " + num(in.fineSize) + " m is not below the box's Element Size " + num(elementSize_) +
                           " m (the coarse size far from the refinement)",
                       "0 < Fine Size < Element Size (m)");
    if (in.target == "Face") {
      if (in.face.empty())
        throw InputError(ctx, "Face", "missing: Target 'Face' needs the face", "one of 'x-', 'x+', 'y-', 'y+', 'z-', 'z+'");
      const int axis = in.face[0] - 'x';
      r.kind = SizeRefinement::Kind::Plane;
      r.point = lo;
      if (in.face[1] == '+') r.point = hi;
      r.direction = {0, 0, 0};
      r.direction[axis] = 1;
      return r;
    }
    r.kind = in.target == "Plane" ? SizeRefinement::Kind::Plane : SizeRefinement::Kind::Line;
    if (in.point.empty())
      throw InputError(ctx, "Point", "missing: Target '" + in.target + "' needs a point on it", "{x, y, z} in m");
    if (in.direction.empty())
      throw InputError(ctx, "Direction",
                       std::string("missing: Target '") + in.target + "' needs its " + (in.target == "Plane" ? "normal" : "direction"),
                       "{x, y, z}, non-zero");
    r.point = threeVector(in.point, ctx, "Point");
    r.direction = threeVector(in.direction, ctx, "Direction");
    const double n2 = r.direction[0] * r.direction[0] + r.direction[1] * r.direction[1] + r.direction[2] * r.direction[2];
    if (!(n2 > 0) || !std::isfinite(n2))
      throw InputError(ctx, "Direction", "is the zero vector (or not finite)", "a non-zero {x, y, z}");
    return r;
  }

  std::vector<double> lower_, upper_;
  double elementSize_;
  std::vector<RefinementInput> refinements_;
};

}  // namespace
}  // namespace hotm

HOTM_REGISTER(hotm::GeometrySource, hotm::BoxGeometry, "Box")
