#include "capillary/levelset/curvature.h"

#include <openvdb/tools/Filter.h>
#include <openvdb/tree/LeafManager.h>

#include <algorithm>
#include <cmath>

namespace capillary {

namespace {

// ∇·(∇φ/|∇φ|) at c by second-order central differences, in 1/m. Differences are taken
// of φ/dx in double precision (OpenVDB's ISMeanCurvature works in the grid's float type
// and gives up on |∇φ|² below float tolerance, which world-unit SDFs at sub-millimetre
// voxels are). Returns 0 where the gradient vanishes.
double meanCurvatureSum(const openvdb::FloatGrid::ConstAccessor& acc, const openvdb::Coord& c,
                        double dx) {
    auto f = [&](int i, int j, int k) {
        return double(acc.getValue(c.offsetBy(i, j, k))) / dx;
    };
    const double f0 = f(0, 0, 0);
    const double fx = 0.5 * (f(1, 0, 0) - f(-1, 0, 0));
    const double fy = 0.5 * (f(0, 1, 0) - f(0, -1, 0));
    const double fz = 0.5 * (f(0, 0, 1) - f(0, 0, -1));
    const double fxx = f(1, 0, 0) - 2 * f0 + f(-1, 0, 0);
    const double fyy = f(0, 1, 0) - 2 * f0 + f(0, -1, 0);
    const double fzz = f(0, 0, 1) - 2 * f0 + f(0, 0, -1);
    const double fxy = 0.25 * (f(1, 1, 0) - f(1, -1, 0) - f(-1, 1, 0) + f(-1, -1, 0));
    const double fxz = 0.25 * (f(1, 0, 1) - f(1, 0, -1) - f(-1, 0, 1) + f(-1, 0, -1));
    const double fyz = 0.25 * (f(0, 1, 1) - f(0, 1, -1) - f(0, -1, 1) + f(0, -1, -1));
    const double g2 = fx * fx + fy * fy + fz * fz;
    if (g2 < 1e-12) return 0.0;
    const double num = fxx * (fy * fy + fz * fz) + fyy * (fx * fx + fz * fz) +
                       fzz * (fx * fx + fy * fy) -
                       2 * (fx * fy * fxy + fx * fz * fxz + fy * fz * fyz);
    return num / (g2 * std::sqrt(g2)) / dx;
}

}  // namespace

openvdb::FloatGrid::Ptr computeCurvature(const GridGeometry& g, const openvdb::FloatGrid& phi,
                                         const CurvatureParams& params) {
    using namespace openvdb;
    const double dx = g.dx();
    const FloatGrid* source = &phi;
    FloatGrid::Ptr smoothed;
    if (params.smoothingIterations > 0) {
        smoothed = phi.deepCopy();
        tools::Filter<FloatGrid> filter(*smoothed);
        filter.mean(/*width=*/1, params.smoothingIterations);
        source = smoothed.get();
    }

    FloatGrid::Ptr kappa = FloatGrid::create(0.f);
    kappa->setTransform(g.transform());
    kappa->setName("curvature");
    kappa->tree().topologyUnion(source->tree());
    kappa->tree().voxelizeActiveTiles();
    const float near = float(2 * dx);
    const float kMax = float(params.limit / dx);
    tree::LeafManager<FloatTree> leaves(kappa->tree());
    leaves.foreach([&](FloatTree::LeafNodeType& leaf, size_t) {
        auto acc = source->getConstAccessor();
        for (auto it = leaf.beginValueOn(); it; ++it) {
            const Coord c = it.getCoord();
            if (std::abs(acc.getValue(c)) >= near) {
                leaf.setValueOff(it.pos(), 0.f);
                continue;
            }
            const float k = float(meanCurvatureSum(acc, c, dx));
            it.setValue(std::clamp(k, -kMax, kMax));
        }
    });
    return kappa;
}

}  // namespace capillary
