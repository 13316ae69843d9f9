#include "capillary/levelset/fluid_sdf.h"

#include "capillary/levelset/sampled_gradient.h"

#include <algorithm>
#include <cmath>

#include <openvdb/points/PointConversion.h>
#include <openvdb/points/PointDataGrid.h>
#include <openvdb/points/PointRasterizeSDF.h>
#include <openvdb/tools/FastSweeping.h>
#include <openvdb/tools/PointIndexGrid.h>

namespace capillary {

namespace {
// Adapts a vector of positions to OpenVDB's point-list interface.
struct PositionList {
    using PosType = openvdb::Vec3R;
    using value_type = openvdb::Vec3R;
    const std::vector<openvdb::Vec3f>& p;
    size_t size() const { return p.size(); }
    void getPos(size_t n, openvdb::Vec3R& xyz) const { xyz = p[n]; }
};

// The ghost image of a particle at x beyond the wetting collider nearest it (header):
// mirrored, and sheared by 2 φs cot θ along the wall towards the dry side, the direction
// from `previous` (the last substep's φf) where its tangential gradient is clear; κ⊥ is
// read at `source`, the particle x is (or, for an image across a domain wall, came from:
// κ⊥ is given in the domain, and the reflection keeps it).
// False when x is not within `reach` of a collider with a contact angle.
bool wettingGhost(const GridGeometry& g, const SolidSet& solids, const openvdb::FloatGrid* previous,
                  const openvdb::FloatGrid* acrossWalls, double offset, const openvdb::Vec3d& x,
                  const openvdb::Vec3d& source, double reach, openvdb::Vec3d* ghost) {
    const double phiS = solids.phi(x);
    if (phiS >= reach || phiS < 0) return false;
    double theta = solids.contactAngle(x);
    if (std::isnan(theta)) return false;
    if (acrossWalls && offset > 0) {  // the cloud's angle for a surface at θ (header)
        const double kd = std::clamp(
            acrossWalls->getConstUnsafeAccessor().getValue(g.cellOf(source)) * offset, -0.5, 0.5);
        theta = std::acos(std::clamp(std::cos(theta) / (1 - kd), -1.0, 1.0));
    }
    const double dx = g.dx();
    const openvdb::Vec3d n = solids.normal(x, 0.5 * dx);
    *ghost = x - 2 * phiS * n;
    if (!previous) return true;
    const openvdb::Vec3d grad = sampledGradient(previous->getConstUnsafeAccessor(), g, x);
    const openvdb::Vec3d gt = grad - grad.dot(n) * n;
    if (gt.length() <= 0.5) return true;
    // cot θ, the shear per unit height; at most 2R along the wall (θ → 0).
    const double cot = std::cos(theta) / std::max(std::sin(theta), 1e-6);
    const double shift = std::clamp(2 * phiS * cot, -2 * reach, 2 * reach);
    *ghost += shift * gt / gt.length();
    return true;
}
}  // namespace

openvdb::points::PointDataGrid::Ptr makePointDataGrid(const GridGeometry& g,
                                                      const Particles& particles,
                                                      bool withVelocity) {
    using namespace openvdb;
    PositionList list{particles.position};
    auto index = tools::createPointIndexGrid<tools::PointIndexGrid>(list, *g.transform());
    auto points = points::createPointDataGrid<points::NullCodec, points::PointDataGrid>(
        *index, list, *g.transform());
    if (withVelocity) {
        points::appendAttribute<Vec3f>(points->tree(), "v");
        points::PointAttributeVector<Vec3f> v(particles.velocity);
        points::populateAttribute<points::PointDataTree, tools::PointIndexTree,
                                  points::PointAttributeVector<Vec3f>>(points->tree(),
                                                                       index->tree(), "v", v);
    }
    points->setName("particles");
    return points;
}

openvdb::FloatGrid::Ptr buildFluidSdf(const GridGeometry& g, const Particles& particles,
                                      const FluidSdfParams& params, const SolidSet* wettable,
                                      const openvdb::FloatGrid* previous,
                                      const openvdb::FloatGrid* previousAcrossWalls) {
    using namespace openvdb;
    const double dx = g.dx();
    if (particles.size() == 0) {
        auto empty = createLevelSet<FloatGrid>(dx, float(params.halfWidth));
        empty->setTransform(g.transform());
        return empty;
    }
    // Mirror images across the domain walls (see the header).
    Particles mirrored;
    mirrored.position = particles.position;
    std::vector<size_t> source(particles.size());  // the particle each position is or mirrors
    for (size_t i = 0; i < source.size(); ++i) source[i] = i;
    const double reach = params.searchRadiusVoxels * dx;
    // Deep enough that the images' own edge, ~0.2 voxel past the mirrored depth beyond the
    // wall, is farther than the narrow band from every cell inside (header): the band's
    // half width (a shallower mirror leaves φ off a whole drop's).
    const double wallReach = std::max(params.searchRadiusVoxels, double(params.halfWidth)) * dx;
    const openvdb::Vec3d lo = g.min(), hi = g.min() + dx * g.cells().asVec3d();
    for (size_t p = 0; p < particles.size(); ++p) {
        const openvdb::Vec3f& x = particles.position[p];
        int near[3] = {0, 0, 0};  // −1 near the low wall, +1 near the high wall
        for (int a = 0; a < 3; ++a)
            near[a] = x[a] - lo[a] < wallReach ? -1 : (hi[a] - x[a] < wallReach ? 1 : 0);
        for (int mask = 1; mask < 8; ++mask) {
            openvdb::Vec3f m = x;
            bool ok = true;
            for (int a = 0; a < 3 && ok; ++a) {
                if (!(mask & (1 << a))) continue;
                if (near[a] == 0)
                    ok = false;
                else
                    m[a] = float(near[a] < 0 ? 2 * lo[a] - x[a] : 2 * hi[a] - x[a]);
            }
            if (ok) mirrored.position.push_back(m), source.push_back(p);
        }
    }
    // Mirror images across the colliders that have a contact angle (see the header).
    // (The images across the domain walls get theirs too: corners stay symmetric.)
    if (wettable) {
        const size_t n = mirrored.position.size();
        for (size_t i = 0; i < n; ++i) {
            openvdb::Vec3d ghost;
            if (wettingGhost(g, *wettable, previous, previousAcrossWalls,
                             params.ghostOffsetVoxels * dx, openvdb::Vec3d(mirrored.position[i]),
                             openvdb::Vec3d(particles.position[source[i]]), reach, &ghost))
                mirrored.position.push_back(openvdb::Vec3f(ghost));
        }
    }
    auto points = makePointDataGrid(g, mirrored, /*withVelocity=*/false);
    // 1. Zhu–Bridson averaged spheres.
    FloatGrid::Ptr phi = points::rasterizeSmoothSpheres<points::PointDataGrid, FloatGrid>(
        *points, /*radius=*/params.radiusVoxels * dx,
        /*searchRadius=*/params.searchRadiusVoxels * dx, /*halfband=*/params.halfWidth,
        g.transform());
    // 2. Redistance (fast sweeping) over the same band.
    FloatGrid::Ptr sdf = tools::sdfToSdf(*phi, /*isoValue=*/0.f, /*nIter=*/1);
    if (!sdf) sdf = phi;
    // 3. The band outside the surface: the averaged spheres reach only R − r beyond the
    // outermost particles (about 1–1.7 voxels), and the cells past it read the
    // background, which the redistancing sets to the largest distance it found. The
    // curvature's stencils reach 3 voxels, so the band is grown outward to `halfWidth`.
    const int grow =
        params.halfWidth - int(std::floor(params.searchRadiusVoxels - params.radiusVoxels));
    if (grow > 0)
        if (FloatGrid::Ptr wider =
                tools::dilateSdf(*sdf, grow, tools::NN_FACE, /*nIter=*/1,
                                 tools::FastSweepingDomain::SWEEP_GREATER_THAN_ISOVALUE))
            sdf = wider;
    sdf->setTransform(g.transform());
    sdf->setGridClass(GRID_LEVEL_SET);
    sdf->setName("surface");
    return sdf;
}

}  // namespace capillary
