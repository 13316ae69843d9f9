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

// κ averaged over the nearby surface: at each cell, the mean of the interface values
// κ_Γ = (1 − θ) κ_n + θ κ_m on every grid edge (n, m = n + e_a) that φ crosses, for the
// cells n within `radius` voxels (a cube), weighted by a tent in the distance from the
// crossing point, 1 − |x_Γ − c|/(radius + 1). Interface values, not cell values: the
// level sets of a particle SDF next to its zero set are not parallel to it (measured on
// a seeded drop, R = 8 voxels: cells ½–1 voxel outside read κR/2 = 1.33, just inside
// 0.83), so averaging cell values biased κ by +10%; the crossings are what the pressure
// uses (pressure_projection.h).
openvdb::FloatGrid::Ptr averageAlongSurface(const GridGeometry& g, const openvdb::FloatGrid& phi,
                                            const openvdb::FloatGrid& kappa, int radius) {
    using namespace openvdb;
    FloatGrid::Ptr out = kappa.deepCopy();
    tree::LeafManager<FloatTree> leaves(out->tree());
    leaves.foreach([&](FloatTree::LeafNodeType& leaf, size_t) {
        auto k = kappa.getConstAccessor();
        auto p = phi.getConstAccessor();
        for (auto it = leaf.beginValueOn(); it; ++it) {
            const Coord c = it.getCoord();
            double sum = 0, wsum = 0;
            for (int i = -radius; i <= radius; ++i)
                for (int j = -radius; j <= radius; ++j)
                    for (int l = -radius; l <= radius; ++l) {
                        const Coord n = c.offsetBy(i, j, l);
                        float kn = 0;
                        // Beyond a domain wall φf is a mirror image only ~2 voxels deep.
                        if (!g.insideDomain(n) || !k.probeValue(n, kn)) continue;
                        const double pn = p.getValue(n);
                        for (int a = 0; a < 3; ++a) {
                            Coord m = n;
                            m[a] += 1;
                            float km = 0;
                            const double pm = p.getValue(m);
                            if ((pn < 0) == (pm < 0) || !g.insideDomain(m) || !k.probeValue(m, km))
                                continue;
                            const double theta = pn / (pn - pm);
                            Vec3d d(i, j, l);
                            d[a] += theta;
                            const double w = 1 - d.length() / (radius + 1);
                            if (w <= 0) continue;
                            sum += w * ((1 - theta) * kn + theta * km);
                            wsum += w;
                        }
                    }
            if (wsum > 0) it.setValue(float(sum / wsum));
        }
    });
    return out;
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
    if (params.averagingRadius > 0) kappa = averageAlongSurface(g, *source, *kappa, params.averagingRadius);
    return kappa;
}

}  // namespace capillary
