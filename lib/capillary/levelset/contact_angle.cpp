#include "capillary/levelset/contact_angle.h"

#include "capillary/levelset/sampled_gradient.h"

#include <openvdb/tools/FastSweeping.h>
#include <openvdb/tools/Filter.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/Morphology.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/tree/LeafManager.h>

#include <algorithm>
#include <cmath>

namespace capillary {

namespace {

// φs at the cell centres of the band that lie inside a solid or within `reach` of one.
openvdb::FloatGrid::Ptr solidDistanceNear(const GridGeometry& g, const SolidSet& solids,
                                          const openvdb::MaskGrid& band, double reach) {
    using namespace openvdb;
    FloatGrid::Ptr phiS = FloatGrid::create(float(reach));
    phiS->setTransform(g.transform());
    phiS->tree().topologyUnion(band.tree());
    tree::LeafManager<FloatTree> leaves(phiS->tree());
    leaves.foreach ([&](FloatTree::LeafNodeType& leaf, size_t) {
        for (auto it = leaf.beginValueOn(); it; ++it) {
            const double d = solids.phi(g.cellCenter(it.getCoord()));
            if (d <= reach)
                it.setValue(float(d));
            else {
                it.setValue(float(reach));
                it.setValueOff();
            }
        }
    });
    tools::pruneInactive(phiS->tree());
    return phiS;
}

// φf on the voxels within `margin` of phiS's (26-neighbour dilation): all the stage reads
// and writes, since a solid voxel's redistanced value depends only on φf within its own
// distance of the surface. Sweeping the whole band would also walk the liquid's surface
// far from any wall, at a cost and with no change to the result (docs/performance.md).
// What the clip disturbs
// lies at the region's edge, `margin` voxels from every phiS voxel: leaves outside the
// region are dropped (reading φf's positive background, air, even inside the liquid),
// and the sweeps' seeds there read the clipped neighbours' ±FLT_MAX. A sweep carries
// those at least `margin`·dx, and the write-back clamps to that distance.
openvdb::FloatGrid::Ptr fluidNearSolids(const openvdb::FloatGrid& phiF,
                                        const openvdb::FloatGrid& phiS, int margin) {
    using namespace openvdb;
    MaskTree region(phiS.tree(), false, TopologyCopy());
    tools::dilateActiveValues(region, margin, tools::NN_FACE_EDGE_VERTEX, tools::EXPAND_TILES);
    FloatGrid::Ptr near = phiF.deepCopy();
    near->tree().topologyIntersection(region);
    return near;
}

}  // namespace

openvdb::FloatGrid::Ptr extrapolateContactAngle(const GridGeometry& g,
                                                const openvdb::FloatGrid& phiF,
                                                const SolidSet& solids,
                                                const openvdb::MaskGrid& band,
                                                const ContactAngleParams& params) {
    using namespace openvdb;
    const double dx = g.dx();
    const double smoothReach = params.smoothingBandVoxels * dx;
    const FloatGrid::Ptr phiS = solidDistanceNear(g, solids, band, std::max(smoothReach, 0.0));

    // Algorithm 1 reads φf up to depth·dx into the solid; the particle SDF is a distance
    // only ~1.5 voxels out (its redistancing's band), so fast sweeping carries it out
    // (tools::maskSdf into the solid voxels alone is not used: it is off by up to 4 voxels).
    // Both sweeps run on φf near the solids only; values past `margin` voxels are clamped
    // in the write-back below (a solid voxel that far from the surface, or cut off from it
    // in the clipped region, reads a saturated distance of the right sign).
    const int reachVoxels = int(std::ceil(params.depthVoxels)) + 1;
    const int margin = reachVoxels + 1;
    const FloatGrid::Ptr near = fluidNearSolids(phiF, *phiS, margin);
    // (With no surface near the solids the sweeps do not run and leave ±FLT_MAX: Algorithm 1
    // skips those voxels, and the write-back clamps them to air or liquid by sign.)
    const FloatGrid::Ptr particles =
        tools::dilateSdf(*near, reachVoxels, tools::NN_FACE_EDGE_VERTEX, /*nIter=*/1,
                         tools::FastSweepingDomain::SWEEP_GREATER_THAN_ISOVALUE);
    FloatGrid::Ptr wet = particles->deepCopy();
    wet->tree().topologyUnion(phiS->tree());

    // Algorithm 1 in the solid voxels of colliders with a contact angle.
    const double depth = params.depthVoxels * dx;
    tree::LeafManager<FloatTree> leaves(wet->tree());
    leaves.foreach ([&](FloatTree::LeafNodeType& leaf, size_t) {
        auto s = phiS->getConstAccessor();
        auto p = particles->getConstUnsafeAccessor();
        for (auto it = leaf.beginValueOn(); it; ++it) {
            float ps;
            if (!s.probeValue(it.getCoord(), ps) || ps > 0.f) continue;
            const openvdb::Vec3d x = g.cellCenter(it.getCoord());
            const double pf = p.getValue(it.getCoord());
            if (pf >= depth) continue;
            const double theta = solids.contactAngle(x);
            if (std::isnan(theta)) continue;
            // The particle surface at the wall point above x (for the voxels beneath it).
            const openvdb::Vec3d n = solids.normal(x, 0.5 * dx);
            const openvdb::Vec3d wall = x - double(ps) * n;
            const double atWall = tools::BoxSampler::sample(p, g.worldToIndex(wall));
            // |∇t φf| at the wall (header: a = φf(wall) / |∇t φf|).
            const openvdb::Vec3d grad = sampledGradient(p, g, wall);
            const double slope = (grad - grad.dot(n) * n).length();
            it.setValue(float(contactAngleExtrapolation(ps, theta, atWall, slope)));
        }
    });

    // Redistance (the construction is a distance only along the contact line's normal
    // plane), then smooth inside the solid near its surface. Only inside: smoothing the
    // liquid's own surface near the wall too (|φs| ≤ band) would shift it against the
    // particles there, and a θ = 90° hemisphere diverges.
    if (FloatGrid::Ptr r = tools::sdfToSdf(*wet, /*isoValue=*/0.f, /*nIter=*/1)) wet = r;
    if (params.smoothingIterations > 0) {
        FloatGrid::Ptr alpha = FloatGrid::create(0.f);
        alpha->setTransform(g.transform());
        alpha->tree().topologyUnion(phiS->tree());
        tree::LeafManager<FloatTree> a(alpha->tree());
        a.foreach ([&](FloatTree::LeafNodeType& leaf, size_t) {
            auto s = phiS->getConstAccessor();
            for (auto it = leaf.beginValueOn(); it; ++it)
                it.setValue(s.getValue(it.getCoord()) <= 0.f &&
                                    s.getValue(it.getCoord()) >= -smoothReach
                                ? 1.f
                                : 0.f);
        });
        tools::Filter<FloatGrid, FloatGrid> filter(*wet);
        filter.gaussian(/*width=*/1, params.smoothingIterations, alpha.get());
    }
    // The stage changes φf only inside the solids (φs ≤ 0): everywhere else the particle
    // SDF stands as stage 3 left it. The redistancing also rewrites, and prunes, the values
    // stage 3 left inactive, which the other stages read; and written back into the liquid
    // cells beside the wall too, it would move the liquid's own crossings there and read
    // the wall column's curvature at a third of the meniscus's (a 30° slot meniscus
    // settles too wetting: docs/validation.md).
    // Only the solid voxels join φf's topology (phiS is not read past here, so it keeps
    // those alone): the band's voxels outside the solids keep stage 3's activity, and no
    // inactive ±background value turns active there.
    tree::LeafManager<FloatTree>(phiS->tree()).foreach ([](FloatTree::LeafNodeType& leaf, size_t) {
        for (auto it = leaf.beginValueOn(); it; ++it)
            if (*it > 0.f) it.setValueOff();
    });
    FloatGrid::Ptr result = phiF.deepCopy();
    result->tree().topologyUnion(phiS->tree());
    const float limit = float(margin * dx);
    tree::LeafManager<FloatTree> out(result->tree());
    out.foreach ([&](FloatTree::LeafNodeType& leaf, size_t) {
        auto s = phiS->getConstAccessor();
        auto w = wet->getConstAccessor();
        for (auto it = leaf.beginValueOn(); it; ++it) {
            if (!s.isValueOn(it.getCoord())) continue;
            const float v = w.getValue(it.getCoord());  // NaN: keep φf's side, at the clamp
            it.setValue(std::isnan(v) ? (*it < 0.f ? -limit : limit)
                                      : std::clamp(v, -limit, limit));
        }
    });
    wet = result;
    wet->setTransform(g.transform());
    wet->setGridClass(GRID_LEVEL_SET);
    wet->setName("surface_wetted");
    return wet;
}

}  // namespace capillary
