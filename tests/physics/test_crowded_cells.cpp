// Reseeding's crowded cells (particles/seeding.h): a cell holding more than
// max_particles_per_cell passes its excess to its emptiest neighbours instead of
// deleting it, so the particles — the liquid's mass — are all kept.
//
// Exact answers on a 6³ grid (1 mm voxels) whose cells x ≤ 2 are liquid (φf = (x − 2.5)
// voxels: x = 2 half a voxel deep, x = 1 one and a half) and x ≥ 3 air, uniform grid
// velocity (0.1, 0.2, −0.3) m/s, particles_per_cell 8, cap 16, a crowded cell (2,2,2) of
// 30 particles:
//  - with its liquid neighbours at 8 except one at 4, that one is filled to 8 before any
//    other passes 8, and the rest spread one each over the liquid neighbours (as deep as
//    the cell or deeper; none above 9), none into the air;
//  - with every liquid neighbour full and the air beside it empty, the excess stays: a
//    particle never moves towards the surface.
// In both the count is kept and each moved particle carries the grid velocity.
#include "capillary/geometry/solid_set.h"
#include "capillary/particles/particle_bins.h"
#include "capillary/particles/seeding.h"

#include <gtest/gtest.h>

#include <map>

namespace capillary {
namespace {

struct Crowd {
    GridGeometry g{{0, 0, 0}, {0.006, 0.006, 0.006}, 0.001};
    openvdb::FloatGrid::Ptr phi = openvdb::FloatGrid::create(0.f);
    openvdb::MaskGrid::Ptr band = openvdb::MaskGrid::create(false);
    Particles particles;
    const openvdb::Coord crowded{2, 2, 2};
    const openvdb::Vec3f velocity{0.1f, 0.2f, -0.3f};

    Crowd() {
        phi->setTransform(g.transform());
        band->setTransform(g.transform());
        for (auto it = openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(6)).begin(); it; ++it) {
            band->tree().setValueOn(*it);
            phi->tree().setValue(*it, float(((*it)[0] - 2.5) * g.dx()));
        }
        fill(crowded, 30);
    }
    bool liquid(const openvdb::Coord& c) const { return c[0] <= 2; }
    // n particles in cell c, at its sample points, at rest (moved ones take the grid's).
    void fill(const openvdb::Coord& c, int n) {
        for (int i = 0; i < n; ++i)
            particles.add(
                openvdb::Vec3f(g.indexToWorld(samplePointInCell(c, i % 8, 8, uint64_t(i / 8)))),
                openvdb::Vec3f(0.f));
    }
    // The 26 neighbours of the crowded cell, `count(cell)` particles each.
    template <typename Count>
    void fillNeighbours(Count count) {
        for (auto it = openvdb::CoordBBox(crowded.offsetBy(-1), crowded.offsetBy(1)).begin(); it;
             ++it)
            if (*it != crowded) fill(*it, count(*it));
    }
    void fillNeighbours(int liquidCount, int airCount) {
        fillNeighbours([&](const openvdb::Coord& n) { return liquid(n) ? liquidCount : airCount; });
    }
    // Reseeds once; returns the count per cell afterwards.
    std::map<openvdb::Coord, int> reseed(ReseedCounts* counts) {
        MacVelocity u = MacVelocity::create(g, *band);
        for (int a = 0; a < 3; ++a)
            for (auto it = u.comp[a]->beginValueOn(); it; ++it) it.setValue(velocity[a]);
        const size_t before = particles.size();
        const ParticleBins bins = ParticleBins::build(g, particles);
        *counts = reseedParticles(g, bins, *phi, *band, u, WallGhost::FreeSlip, SolidSet(),
                                  Transfer::Apic, 8, 0, 16, 10 * g.dx(), 7, particles);
        EXPECT_EQ(particles.size(), before) << "a particle was deleted";
        std::map<openvdb::Coord, int> perCell;
        size_t moving = 0;
        for (size_t i = 0; i < particles.size(); ++i) {
            ++perCell[g.cellOf(openvdb::Vec3d(particles.position[i]))];
            if (particles.velocity[i] == openvdb::Vec3f(0.f)) continue;
            ++moving;
            EXPECT_NEAR((particles.velocity[i] - velocity).length(), 0, 1e-6) << "particle " << i;
        }
        EXPECT_EQ(moving, counts->relocated);
        return perCell;
    }
};

TEST(CrowdedCell, ExcessFillsTheEmptiestLiquidNeighbourFirstAndIsKept) {
    Crowd d;
    const openvdb::Coord sparse{1, 2, 2};
    d.fillNeighbours([&](const openvdb::Coord& n) {
        return !d.liquid(n) ? 0 : n == sparse ? 4 : 8;
    });
    ReseedCounts counts;
    auto perCell = d.reseed(&counts);
    EXPECT_EQ(counts.relocated, 14u);
    EXPECT_EQ(perCell[d.crowded], 16);
    EXPECT_GE(perCell[sparse], 8);  // filled up to the others before any passes 8
    int intoLiquid = 8 - 4;         // the sparse cell started 4 below the others

    for (const auto& [cell, n] : perCell) {
        if (cell == d.crowded) continue;
        if (d.liquid(cell)) {
            EXPECT_LE(n, 9) << cell;
            intoLiquid += n - 8;
        } else {
            ADD_FAILURE() << "a particle went into the air cell " << cell;
        }
    }
    EXPECT_EQ(intoLiquid, 14);
}

TEST(CrowdedCell, WithTheLiquidAroundItFullTheExcessStaysOutOfTheAir) {
    Crowd c;
    c.fillNeighbours(16, 0);
    ReseedCounts counts;
    auto perCell = c.reseed(&counts);
    EXPECT_EQ(counts.relocated, 0u);
    EXPECT_EQ(perCell[c.crowded], 30);
    for (const auto& [cell, n] : perCell)
        if (!c.liquid(cell)) ADD_FAILURE() << n << " particles went into the air cell " << cell;
}

}  // namespace
}  // namespace capillary
