// The domain walls as planes of symmetry: a run cut by walls must be the whole run's part.
//
// The octant tests (drop_util.h) simulate a drop centred on the domain's corner and read
// the three walls as exact mirrors. This checks the claim stage by stage against the
// whole drop: the whole domain is given the cut run's particles and their mirror images
// across the cut planes (positions, velocities and APIC matrices reflected), both take
// the same substeps, and the cut run's level set, curvature, pressure, face velocities
// and particles are compared with the whole run's in the same region, where an exact
// mirror makes them equal up to the pressure solve's tolerance (here 1e-12 relative).
//
// Reference: equality. Asserted after 5 substeps of an R = 2 mm drop at R/dx = 8 (the
// surface-tension flow formed and carried by the particles): the largest difference of
// each field below 1e-4 of that field's largest value (φf: 1e-3 dx), and the kinetic
// energy the whole's share to 1e-4. Measured 2026-12-24: at most 1.0e-5 (particle
// velocities); before that day's fixes the octant's pressure differed by 0.16 Pa of 88
// (the curvature fit leaned towards +x, +y, +z and φf's band ended 1.5 voxels outside
// the surface), its extrapolated faces by 7% and its particle velocities by 3% (the wall
// faces' breadth-first fill, the particles clamped 0.05 voxel inside the walls), and with
// the domain walls' old zero beyond their last samples by up to 70%.
// Reseeding is off (min 0, max 1000 particles per cell): it places new particles by a
// per-run random sequence that no mirror reproduces.
#include "drop_util.h"

#include <gtest/gtest.h>

#include <map>

using namespace capillary;

namespace {

// Worst difference of one field and the largest magnitude of the field itself.
struct Difference {
    double worst = 0, scale = 0;
    void add(double a, double b) {
        worst = std::max(worst, std::abs(a - b));
        scale = std::max(scale, std::abs(a));
    }
};

struct Mismatch {
    Difference phi, curvature, pressure, face, particle, position;
};

// The particles and their images across the planes x_a = 0 of the axes in `mirrored`.
Particles withImages(const Particles& part, const std::array<bool, 3>& mirrored) {
    Particles all;
    for (int m = 0; m < 8; ++m) {
        bool used = true;
        openvdb::Vec3f s(1.f);
        for (int a = 0; a < 3; ++a)
            if (m & (1 << a)) used = used && mirrored[a], s[a] = -1.f;
        if (!used) continue;
        for (size_t p = 0; p < part.size(); ++p) {
            openvdb::Mat3s c = part.affine[p];
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) c(a, b) *= s[a] * s[b];  // ∇(S u(S x)) = S ∇u S
            all.add(part.position[p] * s, part.velocity[p] * s, c);
        }
    }
    return all;
}

Mismatch compare(const Simulation& cut, const Simulation& whole, const openvdb::Coord& shift) {
    Mismatch r;
    const GridGeometry& g = cut.geometry();
    const double dx = g.dx();
    auto inside = [&](const openvdb::Coord& c) {
        for (int b = 0; b < 3; ++b)
            if (c[b] < 0 || c[b] >= g.cells()[b]) return false;
        return true;
    };
    // φf within its band's half width (3 voxels) of the surface; κ where the pressure
    // reads it (|φf| < dx, levelset/curvature.h); p at every fluid cell.
    auto phiW = whole.fluidSdf().getConstAccessor();
    for (auto it = cut.fluidSdf().cbeginValueOn(); it; ++it)
        if (inside(it.getCoord()) && std::abs(*it) < 2.9 * dx)
            r.phi.add(*it / dx, phiW.getValue(it.getCoord() + shift) / dx);
    auto phiC = cut.fluidSdf().getConstAccessor();
    auto kW = whole.curvature()->getConstAccessor();
    for (auto it = cut.curvature()->cbeginValueOn(); it; ++it)
        if (inside(it.getCoord()) && std::abs(phiC.getValue(it.getCoord())) < dx)
            r.curvature.add(*it, kW.getValue(it.getCoord() + shift));
    auto pW = whole.pressure().getConstAccessor();
    for (auto it = cut.pressure().cbeginValueOn(); it; ++it)
        r.pressure.add(*it, pW.getValue(it.getCoord() + shift));
    for (int a = 0; a < 3; ++a) {
        auto uW = whole.velocity().comp[a]->getConstAccessor();
        for (auto it = cut.velocity().comp[a]->cbeginValueOn(); it; ++it)
            if (inside(it.getCoord())) r.face.add(*it, uW.getValue(it.getCoord() + shift));
    }
    // Particles: each matched to the whole run's nearest in the cut run's region.
    std::map<std::array<int, 3>, std::vector<size_t>> byCell;
    const Particles& wp = whole.particles();
    for (size_t p = 0; p < wp.size(); ++p) {
        const openvdb::Coord c = g.cellOf(openvdb::Vec3d(wp.position[p]));
        if (inside(c)) byCell[{c[0], c[1], c[2]}].push_back(p);
    }
    const Particles& cp = cut.particles();
    for (size_t p = 0; p < cp.size(); ++p) {
        const openvdb::Vec3d x(cp.position[p]);
        const openvdb::Coord c = g.cellOf(x);
        double best = std::numeric_limits<double>::infinity();
        size_t match = 0;
        for (int i = -1; i <= 1; ++i)
            for (int j = -1; j <= 1; ++j)
                for (int k = -1; k <= 1; ++k) {
                    auto f = byCell.find({c[0] + i, c[1] + j, c[2] + k});
                    if (f == byCell.end()) continue;
                    for (size_t q : f->second) {
                        const double d = (openvdb::Vec3d(wp.position[q]) - x).length();
                        if (d < best) best = d, match = q;
                    }
                }
        r.position.add(best / dx, 0);
        for (int a = 0; a < 3; ++a) r.particle.add(cp.velocity[p][a], wp.velocity[match][a]);
    }
    return r;
}

// The drop of radius R at the origin in the domain cut at x_a = 0 for the axes in
// `mirrored` (else from −E), moving at `velocity`, against the whole drop in [−E, E]³.
void checkMirror(const std::array<bool, 3>& mirrored, const openvdb::Vec3d& velocity) {
    const double R = 0.002, dx = R / 8, E = 1.5 * R;
    const std::string drop =
        fmt::format("    - sphere: {{center: [0, 0, 0], radius: {}, velocity: [{}, {}, {}]}}", R,
                    velocity[0], velocity[1], velocity[2]);
    const std::vector<std::string> keys = {"solver.min_particles_per_cell=0",
                                           "solver.max_particles_per_cell=1000",
                                           "solver.pressure_rtol=1e-12"};
    std::string cutYaml = test::dropScene(-E, E, dx, drop);
    // dropScene writes min: [lo, lo, lo]; the cut axes start at 0.
    const std::string lo = fmt::format("min: [{0}, {0}, {0}]", -E);
    cutYaml.replace(cutYaml.find(lo), lo.size(),
                    fmt::format("min: [{}, {}, {}]", mirrored[0] ? 0.0 : -E, mirrored[1] ? 0.0 : -E,
                                mirrored[2] ? 0.0 : -E));
    Simulation cut(test::sceneFrom(cutYaml, keys));
    Simulation whole(test::sceneFrom(test::dropScene(-E, E, dx, drop), keys),
                     withImages(cut.particles(), mirrored));
    int copies = 1;
    openvdb::Coord shift(0);
    for (int a = 0; a < 3; ++a)
        if (mirrored[a]) copies *= 2, shift[a] = whole.geometry().cells()[a] / 2;
    Mismatch m;
    double keCut = 0, keWhole = 0;
    for (int n = 1; n <= 5; ++n) {
        const TimeStep ts = cut.nextTimeStep(std::numeric_limits<double>::infinity());
        keCut = cut.substep(ts).kineticEnergy;
        keWhole = whole.substep(ts).kineticEnergy / copies;
        m = compare(cut, whole, shift);
    }
    std::printf(
        "cut at x, y, z = %d %d %d, drop at (%g, %g, %g) m/s, after 5 substeps: kinetic "
        "energy %.6g vs the whole's share %.6g J; worst differences: phi %.2g dx, "
        "curvature %.2g of %.3g 1/m, pressure %.2g of %.3g Pa, faces %.2g of %.3g m/s, "
        "particles %.2g of %.3g m/s and %.2g dx apart\n",
        int(mirrored[0]), int(mirrored[1]), int(mirrored[2]), velocity[0], velocity[1], velocity[2],
        keCut, keWhole, m.phi.worst, m.curvature.worst, m.curvature.scale, m.pressure.worst,
        m.pressure.scale, m.face.worst, m.face.scale, m.particle.worst, m.particle.scale,
        m.position.worst);
    EXPECT_NEAR(keCut / keWhole, 1.0, 1e-4);
    EXPECT_LT(m.phi.worst, 1e-3);
    EXPECT_LT(m.curvature.worst, 1e-4 * m.curvature.scale);
    EXPECT_LT(m.pressure.worst, 1e-4 * m.pressure.scale);
    EXPECT_LT(m.face.worst, 1e-4 * m.face.scale);
    EXPECT_LT(m.particle.worst, 1e-4 * m.particle.scale);
    EXPECT_LT(m.position.worst, 1e-4);
}

}  // namespace

// Three planes meeting at the drop's centre: the octant runs of the surface-tension tests.
TEST(SymmetryPlanes, OctantStaticDropIsTheWholeDropsOctant) {
    checkMirror({true, true, true}, openvdb::Vec3d(0.0));
}

// A drop sliding at 0.05 m/s along two free-slip walls (planes y = 0 and z = 0): the
// tangential flow beside them, which the walls' ghost (grid/mac_velocity.h) carries.
TEST(SymmetryPlanes, QuarterDropSlidingAlongTwoWallsIsTheWholeDropsQuarter) {
    checkMirror({false, true, true}, openvdb::Vec3d(0.05, 0, 0));
}
