// Surface tension over long runs: a cube of water relaxing toward a sphere, and a static
// drop held for 2000 substeps.
//
// Reference: with no gravity a liquid cube (side 3.2 mm, volume-equivalent radius
// 1.98 mm) is pulled toward the sphere of the same volume. Incompressible flow keeps the
// volume; surface tension turns surface energy into motion that, inviscid, sloshes
// between surface and kinetic forms; what must hold is that the kinetic energy over the
// last third of the run stays below its peak over the first two thirds (it decays,
// through the transfers' numerical dissipation, rather than grows).
// Static drop, R = 2 mm, R/dx = 8, 2000 substeps at the default capillary dt: bounded.
//
// Issue 7's targets and what holds (docs/method-notes.md, "Seeding inset and the two
// volume readings" and "Spurious currents of a mirror-seeded drop"):
//   cube volume within 2%         met for the liquid (Simulation::liquidVolume, the
//                                 region the particles fill), asserted 2%. The cube
//                                 is whole, not an octant: the octant is the whole cube
//                                 seeded mirror-symmetrically (test_symmetry_planes.cpp),
//                                 and its one eighth of the particles reads the liquid
//                                 with more noise, which the whole cube's eight
//                                 independently seeded octants average down. The level
//                                 set lies the seeding inset (0.75 voxel) beyond the
//                                 liquid, so its volume adds area × inset and falls as
//                                 the cube's area does (6 → 4.84 V^⅔: −5.5%; held
//                                 under 7%). Measured: scripts/verify.py --full
//                                 cube-relaxation.
//   static drop kinetic energy    met with the paraboloid-fit curvature: octant, 2000
//   never above its early peak    substeps (0.37 s at c = 1). The octant keeps more
//                                 spurious current than a whole drop seeded at random;
//                                 a whole drop seeded with the octant's particles and
//                                 their images reads as the octant, so the current is
//                                 the symmetric seed's, with the density correction,
//                                 not the walls'. With central differences the late
//                                 peak is several times the early one and the volume
//                                 wanders. Asserted: the late peak below the early one,
//                                 volume within 2%.
#include "drop_util.h"

#include <gtest/gtest.h>

using namespace capillary;

TEST(CubeRelaxation, VolumeKeptAndKineticEnergyDecays) {
    const double a = 0.0016, dx = a / 8;  // the cube [−a, a]³, whole (header)
    Simulation sim(test::sceneFrom(test::dropScene(
        -2.5 * a, 2.5 * a, dx,
        fmt::format("    - box: {{min: [{0}, {0}, {0}], max: [{1}, {1}, {1}]}}", -a, a))));
    test::runSubsteps(sim, 1);
    const double v0 = sim.fluidVolume(), liquid0 = sim.liquidVolume();
    std::vector<double> ke;
    double worstVolume = 0, worstLiquid = 0;
    test::runSubsteps(sim, 360, [&](const SubstepStats& s) {
        ke.push_back(s.kineticEnergy);
        worstVolume = std::max(worstVolume, std::abs(s.volume / v0 - 1));
        worstLiquid = std::max(worstLiquid, std::abs(s.liquidVolume / liquid0 - 1));
    });
    const size_t third = ke.size() / 3;
    const double early = *std::max_element(ke.begin(), ke.end() - long(third));
    const double late = *std::max_element(ke.end() - long(third), ke.end());
    std::printf(
        "cube: liquid volume drift at most %.2f%%, level set at most %.2f%%; kinetic "
        "energy peak %.3g J, last third peak %.3g J (%.0f%%); t = %.1f ms\n",
        100 * worstLiquid, 100 * worstVolume, early, late, 100 * late / early, 1e3 * sim.time());
    EXPECT_LT(worstLiquid, 0.02);
    EXPECT_LT(worstVolume, 0.07);
    EXPECT_LT(late, early);
    EXPECT_GT(early, 0);  // it moved: surface tension acted
}

TEST(StaticDrop, BoundedForTwoThousandSubsteps) {
    const double R = 0.002, dx = R / 8;
    Simulation sim(test::sceneFrom(test::octantScene(
        1.5 * R, dx, fmt::format("    - sphere: {{center: [0, 0, 0], radius: {}}}", R))));
    double earlyPeak = 0, latePeak = 0, worstVolume = 0;
    test::runSubsteps(sim, 1);
    const double v0 = sim.fluidVolume();
    test::runSubsteps(sim, 2000, [&](const SubstepStats& s) {
        (s.step <= 200 ? earlyPeak : latePeak) =
            std::max(s.step <= 200 ? earlyPeak : latePeak, s.kineticEnergy);
        worstVolume = std::max(worstVolume, std::abs(s.volume / v0 - 1));
        ASSERT_TRUE(std::isfinite(s.kineticEnergy)) << "substep " << s.step;
    });
    std::printf(
        "static drop, 2000 substeps (%.1f ms): kinetic energy peak %.3g J in the first "
        "200, %.3g J after; volume drift at most %.2f%%; U* at the end %.3g\n",
        1e3 * sim.time(), earlyPeak, latePeak, 100 * worstVolume,
        test::spuriousCurrent(sim.maxParticleSpeed(), 2 * R));
    EXPECT_LT(latePeak, earlyPeak);
    EXPECT_LT(worstVolume, 0.02);
}
