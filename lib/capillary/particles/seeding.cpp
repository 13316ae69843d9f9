#include "capillary/particles/seeding.h"

#include "capillary/geometry/analytic_shape.h"
#include "capillary/particles/advection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace capillary {

openvdb::Vec3d samplePointInCell(const openvdb::Coord& c, int i, int perCell, uint64_t seed) {
    const uint64_t key =
        uint64_t(int64_t(c[0]) * 73856093 ^ int64_t(c[1]) * 19349663 ^ int64_t(c[2]) * 83492791) ^
        (seed << 32);
    const int k = int(std::lround(std::cbrt(double(perCell))));
    openvdb::Vec3d s;
    if (k * k * k == perCell) {  // stratified with jitter
        const int sub[3] = {i % k, (i / k) % k, i / (k * k)};
        for (int a = 0; a < 3; ++a)
            s[a] = c[a] - 0.5 + (sub[a] + hashUniform(key, uint64_t(3 * i + a))) / k;
    } else {
        for (int a = 0; a < 3; ++a) s[a] = c[a] - 0.5 + hashUniform(key, uint64_t(3 * i + a));
    }
    return s;
}

namespace {
// Is the box face (axis a, side 0 = min, 1 = max) backed by a collider: is every point
// of a half-voxel lattice on it, moved half a voxel outward, inside a solid or outside
// the domain?
bool faceAgainstSolid(const GridGeometry& g, const SolidSet& solids, const Shape& s, int a,
                      int side) {
    if (solids.empty()) return false;
    const int a1 = (a + 1) % 3, a2 = (a + 2) % 3;
    const double dx = g.dx();
    const int n1 = std::max(1, int(std::ceil((s.max[a1] - s.min[a1]) / (0.5 * dx))));
    const int n2 = std::max(1, int(std::ceil((s.max[a2] - s.min[a2]) / (0.5 * dx))));
    for (int i = 0; i <= n1; ++i)
        for (int j = 0; j <= n2; ++j) {
            openvdb::Vec3d x;
            x[a] = side ? s.max[a] + 0.5 * dx : s.min[a] - 0.5 * dx;
            x[a1] = s.min[a1] + (s.max[a1] - s.min[a1]) * i / n1;
            x[a2] = s.min[a2] + (s.max[a2] - s.min[a2]) * j / n2;
            if (g.wallDistance(x) < 0) continue;  // beyond a domain wall
            if (solids.phi(x) > 0) return false;
        }
    return true;
}

// The body shrunk by `inset` (m) wherever its surface is a free surface; a box face on or
// beyond a domain wall, or backed by a collider, stays where it is (the fluid SDF meets
// walls exactly, mirrored; insetting a face pressed against a collider would leave the
// cells along it without particles, air pockets at p = 0 inside the water).
Shape insetShape(const GridGeometry& g, const SolidSet& solids, Shape s, double inset) {
    if (s.kind == ShapeKind::Sphere) {
        s.radius = std::max(0.0, s.radius - inset);
        return s;
    }
    const openvdb::Vec3d lo = g.min(), hi = g.min() + g.dx() * g.cells().asVec3d();
    const double tol = 1e-9 * g.dx();
    const Shape body = s;
    for (size_t a = 0; a < 3; ++a) {
        if (s.min[a] > lo[a] + tol && !faceAgainstSolid(g, solids, body, int(a), 0))
            s.min[a] += inset;
        if (s.max[a] < hi[a] - tol && !faceAgainstSolid(g, solids, body, int(a), 1))
            s.max[a] -= inset;
    }
    return s;
}
}  // namespace

double seedingInset(double particleRadiusVoxels, int particlesPerCell, double dx) {
    const double spacing = 1.0 / std::cbrt(double(particlesPerCell));  // voxels
    return std::max(0.0, particleRadiusVoxels - 0.5 * spacing) * dx;
}

void seedBodies(const GridGeometry& g, const std::vector<FluidBody>& bodies, const SolidSet& solids,
                int perCell, double inset, Particles& particles) {
    std::vector<Shape> shapes;
    for (const FluidBody& body : bodies) shapes.push_back(insetShape(g, solids, body.shape, inset));
    // Overlapping bodies: a point belongs to the first body that contains it (every body
    // draws the same candidates in a cell, so overlaps would otherwise seed them twice).
    auto inEarlierBody = [&](size_t b, const openvdb::Vec3d& x) {
        for (size_t e = 0; e < b; ++e)
            if (signedDistance(shapes[e], x) < 0) return true;
        return false;
    };
    for (size_t b = 0; b < bodies.size(); ++b) {
        const FluidBody& body = bodies[b];
        const Shape& s = shapes[b];
        openvdb::Vec3d lo, hi, centre;
        if (s.kind == ShapeKind::Sphere) {
            centre = toVec(s.center);
            lo = centre - openvdb::Vec3d(s.radius);
            hi = centre + openvdb::Vec3d(s.radius);
        } else {
            lo = toVec(s.min);
            hi = toVec(s.max);
            centre = 0.5 * (toVec(body.shape.min) + toVec(body.shape.max));
        }
        const openvdb::Coord clo = g.cellOf(lo), chi = g.cellOf(hi);
        const openvdb::Vec3d v = toVec(body.velocity), w = toVec(body.angularVelocity);
        // The body's velocity gradient, for APIC: C r = ω × r.
        const openvdb::Mat3s C(0.f, float(-w[2]), float(w[1]), float(w[2]), 0.f, float(-w[0]),
                               float(-w[1]), float(w[0]), 0.f);
        for (int i = std::max(0, clo[0]); i <= std::min(chi[0], g.cells()[0] - 1); ++i)
            for (int j = std::max(0, clo[1]); j <= std::min(chi[1], g.cells()[1] - 1); ++j)
                for (int k = std::max(0, clo[2]); k <= std::min(chi[2], g.cells()[2] - 1); ++k) {
                    const openvdb::Coord c(i, j, k);
                    for (int n = 0; n < perCell; ++n) {
                        const openvdb::Vec3d x =
                            g.indexToWorld(samplePointInCell(c, n, perCell, 0));
                        if (signedDistance(s, x) >= 0 || inEarlierBody(b, x)) continue;
                        if (!solids.empty() && solids.phi(x) <= 0) continue;
                        const openvdb::Vec3d vel = v + w.cross(x - centre);
                        particles.add(openvdb::Vec3f(x), openvdb::Vec3f(vel), C);
                    }
                }
    }
}

namespace {
// A particle at index-space point s carrying the grid's velocity (and, for APIC, its
// gradient).
void addGridParticle(const GridGeometry& g, const MacSampler& sampler, Transfer transfer,
                     const openvdb::Vec3d& s, Particles& out) {
    openvdb::Vec3f v;
    openvdb::Mat3s C = openvdb::Mat3s::zero();
    for (int a = 0; a < 3; ++a) {
        openvdb::Vec3d grad;
        v[a] = float(sampler.component(a, s, &grad));
        if (transfer == Transfer::Apic)
            for (int b = 0; b < 3; ++b) C(a, b) = float(grad[b] / g.dx());
    }
    out.add(openvdb::Vec3f(g.indexToWorld(s)), v, C);
}

// Crowded cells: each particle past the first maxPerCell moves to the emptiest neighbour
// (of 26) in the domain that lies at least as deep in the liquid (φf at its centre no
// higher than the crowded cell's) and holds fewer than maxPerCell, at a free sample point
// there, carrying the grid velocity; with no such neighbour it stays. Marks the moved
// particles in `keep`, appends their replacements to `added`, and records each cell's
// change of count in `change`. Returns the number moved.
size_t passOnCrowdedExcess(const GridGeometry& g, const ParticleBins& bins,
                           const openvdb::FloatGrid& phi, const MacSampler& sampler,
                           const SolidSet& solids, Transfer transfer, int perCell, int maxPerCell,
                           uint64_t step, openvdb::Int32Grid& change, std::vector<char>& keep,
                           Particles& added) {
    auto phiAcc = phi.getConstAccessor();
    auto changeAcc = change.getAccessor();
    ParticleBins::Reader reader = bins.reader();
    const double margin = kSolidClearanceVoxels * g.dx();  // as advection keeps particles
    auto load = [&](const openvdb::Coord& c) { return reader.count(c) + changeAcc.getValue(c); };
    size_t moved = 0;
    for (auto it = bins.counts().cbeginValueOn(); it; ++it) {
        const openvdb::Coord c = it.getCoord();
        const float depthHere = phiAcc.getValue(c);
        auto [b, e] = reader.range(c);
        for (int p = b + maxPerCell; p < e; ++p) {
            openvdb::Coord best;
            openvdb::Vec3d bestPoint;
            int fewest = std::numeric_limits<int>::max();  // the best neighbour's load
            for (int dz = -1; dz <= 1; ++dz)               // x fastest: the first of equals wins
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const openvdb::Coord n = c.offsetBy(dx, dy, dz);
                        if (n == c || !g.insideDomain(n)) continue;
                        const int have = load(n);
                        if (have >= maxPerCell || have >= fewest) continue;
                        if (phiAcc.getValue(n) > depthHere) continue;  // towards the surface
                        // A free point of the neighbour (outside every solid).
                        bool found = false;
                        openvdb::Vec3d s;
                        for (int i = 0; i < perCell && !found; ++i) {
                            s = samplePointInCell(n, (have + i) % perCell, perCell, ~step);
                            found = solids.empty() || solids.phi(g.indexToWorld(s)) >= margin;
                        }
                        if (found) best = n, bestPoint = s, fewest = have;
                    }
            if (fewest == std::numeric_limits<int>::max()) continue;  // nowhere to go
            keep[size_t(p)] = 0;
            changeAcc.setValue(c, changeAcc.getValue(c) - 1);
            changeAcc.setValue(best, changeAcc.getValue(best) + 1);
            addGridParticle(g, sampler, transfer, bestPoint, added);
            ++moved;
        }
    }
    return moved;
}
}  // namespace

ReseedCounts reseedParticles(const GridGeometry& g, const ParticleBins& bins,
                             const openvdb::FloatGrid& phi, const openvdb::MaskGrid& band,
                             const MacVelocity& u, WallGhost walls, const SolidSet& solids,
                             Transfer transfer, int perCell, int minPerCell, int maxPerCell,
                             double depth, uint64_t step, Particles& particles) {
    ReseedCounts counts;
    std::vector<char> keep(particles.size(), 1);
    Particles added;
    MacSampler sampler(u, g, walls);
    auto change = openvdb::Int32Grid::create(0);  // particles moved in (+) and out (−)
    counts.relocated = passOnCrowdedExcess(g, bins, phi, sampler, solids, transfer, perCell,
                                           maxPerCell, step, *change, keep, added);
    // Deep fluid cells (band voxels with φf <= −depth) that are short of particles.
    auto phiAcc = phi.getConstAccessor();
    auto changeAcc = change->getConstAccessor();
    ParticleBins::Reader reader = bins.reader();
    for (auto it = band.cbeginValueOn(); it; ++it) {
        const openvdb::Coord c = it.getCoord();
        if (phiAcc.getValue(c) > -depth) continue;
        if (!g.insideDomain(c)) continue;
        const int have = reader.count(c) + changeAcc.getValue(c);
        if (have >= minPerCell) continue;
        for (int n = have; n < perCell; ++n) {
            const openvdb::Vec3d s = samplePointInCell(c, n, perCell, step + 1);
            if (!solids.empty() && solids.phi(g.indexToWorld(s)) <= 0) continue;
            addGridParticle(g, sampler, transfer, s, added);
            ++counts.added;
        }
    }
    if (counts.relocated) particles.compact(keep);
    for (size_t i = 0; i < added.size(); ++i)
        particles.add(added.position[i], added.velocity[i], added.affine[i]);
    return counts;
}

}  // namespace capillary
