#include "capillary/geometry/solid_fractions.h"

#include <openvdb/tree/LeafManager.h>
#include <tbb/parallel_for.h>

#include <cmath>

namespace capillary {

double faceOpenFraction(const GridGeometry& g, const SolidSet& solids, const openvdb::Coord& c,
                        int axis) {
    if (g.isWallFace(c, axis)) return 0;
    if (solids.empty()) return 1;
    const openvdb::Vec3d fc = g.faceCenter(c, axis);
    const double h = 0.5 * g.dx();
    // Quick exit when the face is farther than its half-diagonal from every solid.
    const double pc = solids.phi(fc);
    if (pc > h * std::sqrt(2.0)) return 1;
    if (pc < -h * std::sqrt(2.0)) return 0;
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    const double s1[4] = {-1, 1, 1, -1}, s2[4] = {-1, -1, 1, 1};
    const double tol = solidSurfaceTolerance(g.dx());
    double p[4];
    for (int k = 0; k < 4; ++k) {
        openvdb::Vec3d x = fc;
        x[a1] += s1[k] * h;
        x[a2] += s2[k] * h;
        p[k] = solids.phi(x);
        if (std::abs(p[k]) < tol) p[k] = 0;  // on the surface: inside (the header says why)
    }
    return 1 - squareFractionInside(p[0], p[1], p[2], p[3]);
}

std::array<openvdb::FloatGrid::Ptr, 3> computeFaceWeights(const GridGeometry& g,
                                                          const SolidSet& solids,
                                                          const openvdb::MaskGrid& mask) {
    std::array<openvdb::FloatGrid::Ptr, 3> w;
    for (int a = 0; a < 3; ++a) {
        w[a] = openvdb::FloatGrid::create(/*background=*/0.f);
        w[a]->setTransform(g.transform());
        w[a]->tree().topologyUnion(mask.tree());
        openvdb::tree::LeafManager<openvdb::FloatTree> leaves(w[a]->tree());
        leaves.foreach ([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
            for (auto it = leaf.beginValueOn(); it; ++it)
                it.setValue(float(faceOpenFraction(g, solids, it.getCoord(), a)));
        });
    }
    return w;
}

}  // namespace capillary
