#include "capillary/particles/advection.h"

#include <tbb/parallel_for.h>

namespace capillary {

namespace {
constexpr int kPushOutPasses = 4;  // enough for the corner of three solids
}  // namespace

void advectParticles(const GridGeometry& g, const MacVelocity& u, WallGhost walls,
                     const SolidSet& solids, double dt, Particles& particles) {
    const double dx = g.dx(), eps = kSolidClearanceVoxels * dx, margin = 1e-4 * dx;
    openvdb::Vec3d lo = g.min(), hi = g.min() + dx * g.cells().asVec3d();
    tbb::parallel_for(tbb::blocked_range<size_t>(0, particles.size(), 1024), [&](const auto& r) {
        MacSampler s(u, g, walls);
        auto vel = [&](const openvdb::Vec3d& x) { return s.velocity(g.worldToIndex(x)); };
        for (size_t p = r.begin(); p < r.end(); ++p) {
            openvdb::Vec3d x(particles.position[p]);
            const openvdb::Vec3d k1 = vel(x);
            const openvdb::Vec3d k2 = vel(x + 0.5 * dt * k1);
            const openvdb::Vec3d k3 = vel(x + 0.75 * dt * k2);
            x += dt * (2.0 * k1 + 3.0 * k2 + 4.0 * k3) / 9.0;
            // Out of the solids along ∇φs; a particle in the concave corner where two
            // colliders meet is pushed out of one into the other, hence a few passes.
            for (int pass = 0; pass < kPushOutPasses && !solids.empty(); ++pass) {
                const double phi = solids.phi(x);
                if (phi >= eps) break;
                x += (eps - phi) * solids.normal(x, 0.25 * dx);
            }
            // Beyond a domain wall: reflected back, with its velocity, as the image the wall
            // stands for would enter (header); a tiny margin keeps it in a domain cell.
            for (int a = 0; a < 3; ++a) {
                if (x[a] >= lo[a] && x[a] <= hi[a]) continue;
                x[a] = x[a] < lo[a] ? 2 * lo[a] - x[a] : 2 * hi[a] - x[a];
                particles.velocity[p][a] = -particles.velocity[p][a];
                openvdb::Mat3s& c = particles.affine[p];
                for (int b = 0; b < 3; ++b)
                    if (b != a) c(a, b) = -c(a, b), c(b, a) = -c(b, a);
            }
            for (int a = 0; a < 3; ++a)
                x[a] = std::min(std::max(x[a], lo[a] + margin), hi[a] - margin);
            particles.position[p] = openvdb::Vec3f(x);
        }
    });
}

}  // namespace capillary
