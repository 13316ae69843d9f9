#include "capillary/particles/emitters.h"

#include "capillary/geometry/analytic_shape.h"
#include "capillary/particles/seeding.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

namespace capillary {

namespace {
constexpr int kDrawsPerParticle = 100;  // rejection-sampling attempts before giving up
constexpr double kMarginVoxels = 0.05;  // from walls and solids, as advection keeps them

void shapeBounds(const Shape& s, openvdb::Vec3d* lo, openvdb::Vec3d* hi) {
    if (s.kind == ShapeKind::Sphere) {
        *lo = toVec(s.center) - openvdb::Vec3d(s.radius);
        *hi = toVec(s.center) + openvdb::Vec3d(s.radius);
    } else {
        *lo = toVec(s.min);
        *hi = toVec(s.max);
    }
}
}  // namespace

Emitters::Emitters(const std::vector<FluidEmitter>& emitters, const GridGeometry& geometry,
                   int particlesPerCell)
    : geometry_(geometry), emitters_(emitters), done_(emitters.size(), 0) {
    const double dx = geometry.dx();
    particleVolume_ = dx * dx * dx / double(std::max(1, particlesPerCell));
}

bool Emitters::cellBounds(size_t i, openvdb::Coord* a, openvdb::Coord* b) const {
    openvdb::Vec3d lo, hi;
    shapeBounds(emitters_[i].shape, &lo, &hi);
    *a = openvdb::Coord::maxComponent(geometry_.cellOf(lo), openvdb::Coord(0));
    *b = openvdb::Coord::minComponent(geometry_.cellOf(hi), geometry_.cells().offsetBy(-1));
    return (*a)[0] <= (*b)[0] && (*a)[1] <= (*b)[1] && (*a)[2] <= (*b)[2];
}

EmitCounts Emitters::emit(double t0, double t1, const SolidSet& solids, uint64_t step,
                          Particles& particles) {
    EmitCounts counts;
    const double dx = geometry_.dx(), margin = kMarginVoxels * dx;
    const openvdb::Vec3d dlo = geometry_.min() + openvdb::Vec3d(margin);
    const openvdb::Vec3d dhi =
        geometry_.min() + dx * geometry_.cells().asVec3d() - openvdb::Vec3d(margin);
    for (size_t i = 0; i < emitters_.size(); ++i) {
        const FluidEmitter& e = emitters_[i];
        const double overlap = std::min(t1, e.end) - std::max(t0, e.start);
        if (!(overlap > 0)) continue;
        // The whole particles owed since the start, less those already emitted: the
        // fraction is carried over without summing round-off (1e-9: a total that is a
        // whole number up to round-off counts as whole).
        const double owed = e.rate * (std::min(t1, e.end) - e.start) / particleVolume_;
        const double whole = std::floor(owed + 1e-9);
        if (!(whole > double(done_[i]))) continue;
        const size_t n = size_t(whole) - done_[i];
        done_[i] += n;

        openvdb::Vec3d lo, hi;
        shapeBounds(e.shape, &lo, &hi);
        for (int a = 0; a < 3; ++a)
            lo[a] = std::max(lo[a], dlo[a]), hi[a] = std::min(hi[a], dhi[a]);
        const openvdb::Vec3f v(float(e.velocity[0]), float(e.velocity[1]), float(e.velocity[2]));
        const uint64_t key = (step << 20) + uint64_t(i);
        uint64_t draw = 0;
        size_t placed = 0;
        const bool room = lo[0] < hi[0] && lo[1] < hi[1] && lo[2] < hi[2];
        for (size_t p = 0; p < n && room; ++p) {
            for (int attempt = 0; attempt < kDrawsPerParticle; ++attempt, ++draw) {
                openvdb::Vec3d x;
                for (int a = 0; a < 3; ++a)
                    x[a] = lo[a] + (hi[a] - lo[a]) * hashUniform(key, 3 * draw + uint64_t(a));
                if (signedDistance(e.shape, x) >= 0) continue;
                if (!solids.empty() && !(solids.phi(x) > margin)) continue;
                particles.add(openvdb::Vec3f(x), v);
                ++placed;
                ++draw;
                break;
            }
        }
        counts.added += placed;
        if (placed < n) {
            counts.dropped += n - placed;
            spdlog::warn(
                "{}: {} of {} particles found no free point (inside a collider or "
                "outside the domain) at t = {:.6g} s and were dropped",
                e.name, n - placed, n, t1);
        }
    }
    return counts;
}

}  // namespace capillary
