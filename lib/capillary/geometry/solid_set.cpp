#include "capillary/geometry/solid_set.h"

#include "capillary/geometry/analytic_shape.h"
#include "capillary/geometry/collider_motion.h"
#include "capillary/geometry/mesh_sdf.h"
#include "capillary/geometry/wetting.h"

#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/Morphology.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace capillary {

struct SolidSet::Solid {
    Collider collider;
    double bandVoxels = 3;
    std::unique_ptr<ColliderMotion> motion;  // mesh colliders only
    std::unique_ptr<MeshSdf> staticSdf;      // a static mesh's AABB tree, built once
    openvdb::MaskGrid::Ptr covered;          // a static mesh: where `phi` is valid
    openvdb::FloatGrid::Ptr phi;             // mesh colliders: φs near the fluid
    openvdb::Vec3fGrid::Ptr velocity;        // mesh colliders that move: u_s on φ's voxels
    std::vector<double> pointContactAngle;   // meshes whose angle varies: radians per point
    openvdb::FloatGrid::Ptr contactAngle;    // ... carried onto φ's voxels

    // The surface fields buildBand carries for this collider (mesh_sdf.h).
    SurfaceFields fields(const std::vector<openvdb::Vec3d>* pointVelocity) const {
        SurfaceFields f;
        f.pointVelocity = pointVelocity;
        if (!pointContactAngle.empty()) {
            f.pointContactAngle = &pointContactAngle;
            f.contactAngleBackground = backgroundContactAngle(collider);
        }
        return f;
    }
};

namespace {

// Half-width of a mesh collider's band, in voxels: the face fractions read φs half a
// diagonal (≤ 0.87 voxel) from a face, the solid faces next to fluid carry the collider
// velocity one voxel deep, the roughness band reaches band_voxels out; plus 1.5 voxels
// so that the trilinear samples of those points never touch the band's clamped edge.
double bandVoxels(const Collider& c) { return std::max(3.0, c.roughness.bandVoxels + 1.5); }

}  // namespace

SolidSet::SolidSet() = default;
SolidSet::~SolidSet() = default;
SolidSet::SolidSet(SolidSet&&) noexcept = default;
SolidSet& SolidSet::operator=(SolidSet&&) noexcept = default;

SolidSet::SolidSet(const std::vector<Collider>& colliders, const GridGeometry& geometry)
    : geometry_(geometry) {
    for (const Collider& c : colliders) {
        auto s = std::make_unique<Solid>();
        s->collider = c;
        s->bandVoxels = bandVoxels(c);
        if (c.isMesh) {
            s->motion = std::make_unique<ColliderMotion>(c.mesh, c.name);
            checkPlausibleSize(s->motion->mesh(), geometry.dx());
            if (hasVaryingContactAngle(c))
                s->pointContactAngle = vertexContactAngles(c, s->motion->mesh());
        }
        solids_.push_back(std::move(s));
    }
}

bool SolidSet::hasMeshes() const {
    return std::any_of(solids_.begin(), solids_.end(),
                       [](const auto& s) { return bool(s->motion); });
}

// A static mesh's band is kept while the fluid stays inside the region it was built
// for; when the fluid leaves it, the band is rebuilt over the union of the old region
// and the new fluid grown by kStaticMarginVoxels, so that a moving drop does not trigger
// a rebuild every substep (the cost per band voxel is in docs/performance.md). Only the
// new fluid is grown: growing the union would compound the margin at every rebuild, and
// a pour down head.off would cover the whole domain within a few dozen substeps.
void SolidSet::moveStatic(Solid& s, const openvdb::MaskGrid& where) {
    constexpr int kStaticMarginVoxels = 8;  // one leaf
    if (s.covered) {
        openvdb::MaskTree outside(where.tree());
        outside.topologyDifference(s.covered->tree());
        if (outside.activeVoxelCount() == 0)
            return;  // (empty() is false: the difference keeps its nodes)
    }
    if (!s.staticSdf) s.staticSdf = std::make_unique<MeshSdf>(s.motion->meshAt(0));
    openvdb::MaskGrid::Ptr region = openvdb::MaskGrid::create(false);
    region->setTransform(geometry_.transform());
    region->tree().topologyUnion(where.tree());
    openvdb::tools::dilateActiveValues(region->tree(), kStaticMarginVoxels,
                                       openvdb::tools::NN_FACE_EDGE_VERTEX,
                                       openvdb::tools::EXPAND_TILES);
    if (s.covered) region->tree().topologyUnion(s.covered->tree());
    SurfaceFields f = s.fields(nullptr);
    s.phi = s.staticSdf->buildBand(*geometry_.transform(), s.bandVoxels, region.get(), nullptr, &f);
    s.contactAngle = f.contactAngle;
    s.covered = region;
}

void SolidSet::moveTo(double t0, double t1, const openvdb::MaskGrid& where) {
    const openvdb::math::Transform& transform = *geometry_.transform();
    for (auto& sp : solids_) {
        Solid& s = *sp;
        if (!s.motion) continue;
        if (s.motion->isStatic()) {
            moveStatic(s, where);
            continue;
        }
        // Forward differencing: the surface at t1, each point's velocity from t0 to t1.
        const std::vector<openvdb::Vec3d> p0 = s.motion->pointsAt(t0);
        TriangleMesh m1 = s.motion->meshAt(t1);
        std::vector<openvdb::Vec3d> pointVelocity(p0.size());
        for (size_t i = 0; i < p0.size(); ++i)
            pointVelocity[i] = (m1.points[i] - p0[i]) / (t1 - t0);
        const MeshSdf sdf(std::move(m1));
        SurfaceFields f = s.fields(&pointVelocity);
        s.phi = sdf.buildBand(transform, s.bandVoxels, &where, nullptr, &f);
        s.velocity = f.velocity;
        s.contactAngle = f.contactAngle;
    }
}

double SolidSet::maxSpeed(double t0, double t1) const {
    double v = 0;
    for (const auto& s : solids_)
        if (s->motion) v = std::max(v, s->motion->maxPointSpeed(t0, t1));
    return v;
}

double SolidSet::phiOf(const Solid& s, const openvdb::Vec3d& x) const {
    if (!s.motion) return signedDistance(s.collider.shape, x);
    if (!s.phi) return std::numeric_limits<double>::max();  // before the first moveTo
    auto acc = s.phi->getConstUnsafeAccessor();
    return openvdb::tools::BoxSampler::sample(acc, geometry_.worldToIndex(x));
}

const SolidSet::Solid* SolidSet::nearest(const openvdb::Vec3d& x, double* phi) const {
    const Solid* best = nullptr;
    double d = std::numeric_limits<double>::max();
    for (const auto& s : solids_) {
        const double di = phiOf(*s, x);
        if (di < d) d = di, best = s.get();
    }
    if (phi) *phi = d;
    return best;
}

double SolidSet::phi(const openvdb::Vec3d& x) const {
    double d;
    nearest(x, &d);
    return d;
}

openvdb::Vec3d SolidSet::normal(const openvdb::Vec3d& x, double h) const {
    const Solid* s = nearest(x, nullptr);
    if (!s) return openvdb::Vec3d(0, 1, 0);
    if (!s->motion) return signedDistanceGradient(s->collider.shape, x, h);
    openvdb::Vec3d g;
    for (int a = 0; a < 3; ++a) {
        openvdb::Vec3d e(0.0);
        e[a] = h;
        g[a] = (phiOf(*s, x + e) - phiOf(*s, x - e)) / (2 * h);
    }
    const double len = g.length();
    return len > 0 ? g / len : openvdb::Vec3d(0, 1, 0);
}

openvdb::Vec3d SolidSet::velocity(const openvdb::Vec3d& x) const {
    const Solid* s = nearest(x, nullptr);
    if (!s || !s->velocity) return openvdb::Vec3d(0.0);
    auto acc = s->velocity->getConstUnsafeAccessor();
    return openvdb::Vec3d(openvdb::tools::BoxSampler::sample(acc, geometry_.worldToIndex(x)));
}

double SolidSet::roughnessMultiplier(const openvdb::Vec3d& x, double dx) const {
    double m = 1, nearestPhi = std::numeric_limits<double>::max();
    for (const auto& s : solids_) {
        const double d = phiOf(*s, x);
        if (d <= s->collider.roughness.bandVoxels * dx && d < nearestPhi) {
            nearestPhi = d;
            m = s->collider.roughness.viscosityMultiplier;
        }
    }
    return m;
}

double SolidSet::maxRoughnessMultiplier() const {
    double m = 1;
    for (const auto& s : solids_) m = std::max(m, s->collider.roughness.viscosityMultiplier);
    return m;
}

double SolidSet::contactAngle(const openvdb::Vec3d& x) const {
    double phi;
    const Solid* s = nearest(x, &phi);
    if (!s || !s->collider.contactAngleDegrees) return std::numeric_limits<double>::quiet_NaN();
    if (s->contactAngle) {
        auto acc = s->contactAngle->getConstUnsafeAccessor();
        return openvdb::tools::BoxSampler::sample(acc, geometry_.worldToIndex(x));
    }
    if (!s->motion && !s->collider.contactAngleRegions.empty()) {
        // The surface point nearest x (a box's gradient is exact away from its edges).
        const openvdb::Vec3d n =
            signedDistanceGradient(s->collider.shape, x, 0.25 * geometry_.dx());
        return surfaceContactAngle(s->collider, x - phi * n);
    }
    return backgroundContactAngle(s->collider);
}

bool SolidSet::hasContactAngles() const {
    return std::any_of(solids_.begin(), solids_.end(),
                       [](const auto& s) { return s->collider.contactAngleDegrees.has_value(); });
}

openvdb::FloatGrid::ConstPtr SolidSet::meshPhi(size_t collider) const {
    return solids_.at(collider)->phi;
}
openvdb::Vec3fGrid::ConstPtr SolidSet::meshVelocity(size_t collider) const {
    return solids_.at(collider)->velocity;
}

}  // namespace capillary
