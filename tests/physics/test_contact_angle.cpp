// DESIGN stage 4: the talk's Algorithm 1 as a function, and the stage that applies it on
// the grid (extrapolate, redistance, smooth near the solid).
#include "capillary/levelset/contact_angle.h"

#include "physics_util.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

namespace capillary {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A contact line along the wall's surface, the liquid meeting the wall at angle θ on one
// side. A solid voxel at depth h (φs = −h), at tangential distance a from the contact
// line (a > 0 on the dry side, a < 0 beneath the liquid). The wall point above it reads
// φf = a sin θ beneath the liquid (its distance to the interface plane), with slope
// sin θ along the wall; on the dry side it reads a with slope 1 where the particle
// surface ends at the wall (its nearest liquid is the contact line), and a sin θ with
// slope sin θ where the ghost particles have continued the surface through the wall at
// θ (levelset/fluid_sdf.h): the distance to that continuation.
struct Voxel {
    double phiS, phiFAtWall, slope;
};
enum class DrySide { EndsAtWall, ContinuedThroughWall };
Voxel besideContactLine(double a, double h, double theta, DrySide dry = DrySide::EndsAtWall) {
    if (a < 0 || dry == DrySide::ContinuedThroughWall)
        return {-h, a * std::sin(theta), std::sin(theta)};
    return {-h, a, 1.0};
}
double extrapolate(const Voxel& v, double theta) {
    return contactAngleExtrapolation(v.phiS, theta, v.phiFAtWall, v.slope);
}

TEST(ContactAngleExtrapolation, NinetyDegreesContinuesTheInterfaceStraightDown) {
    // θ = 90°: the result is the tangential distance a at every depth, on both sides: the
    // zero set is the plane normal to the wall through the contact line.
    for (double a : {-2.0, -0.5, 0.0, 0.5, 1.0, 2.5})
        for (double h : {0.25, 1.0, 3.0})
            EXPECT_NEAR(extrapolate(besideContactLine(a, h, M_PI / 2), M_PI / 2), a, 1e-12)
                << "a = " << a << ", h = " << h;
}

TEST(ContactAngleExtrapolation, ZeroDegreesMakesTheSolidLiquid) {
    // θ → 0: φf = φs on the dry side, negative everywhere in the solid: the wall is part
    // of the liquid.
    for (double a : {-1.0, 0.0, 1.0, 3.0})
        for (double h : {0.5, 2.0}) {
            const double v = extrapolate(besideContactLine(a, h, 0.0), 0.0);
            if (a >= 0) EXPECT_DOUBLE_EQ(v, -h);
            EXPECT_LT(v, 0.0) << "a = " << a << ", h = " << h;
        }
}

TEST(ContactAngleExtrapolation, IsTheDistanceToThePlaneAtTheContactAngle) {
    // The interface continued into the solid as the plane through the contact line at θ to
    // the wall: signed distance a sin θ − h cos θ (positive on the air side), on both sides
    // of the contact line, whether the particle surface ends at the wall or the ghosts
    // have already continued it (reading a = φf(wall) there would give a sin²θ − h cos θ,
    // a plane at 35° for 45°); past 90° the plane runs beneath the liquid (hydrophobic).
    for (DrySide dry : {DrySide::EndsAtWall, DrySide::ContinuedThroughWall})
        for (double theta : {15.0, 30.0, 45.0, 60.0, 75.0, 90.0, 120.0, 150.0})
            for (double a : {-2.0, -0.7, 0.0, 0.7, 2.0})
                for (double h : {0.3, 1.5, 3.5}) {
                    const double t = theta * kDeg;
                    EXPECT_NEAR(extrapolate(besideContactLine(a, h, t, dry), t),
                                a * std::sin(t) - h * std::cos(t), 1e-12)
                        << "θ = " << theta << ", a = " << a << ", h = " << h
                        << (dry == DrySide::EndsAtWall ? ", surface ends at the wall"
                                                       : ", surface continued");
                }
}

TEST(ContactAngleExtrapolation, BeneathTheLiquidTheSolidReadsLiquid) {
    // Under a drop the wall point above reads φf < 0 and is level along the wall (slope
    // 0): every angle up to 90° gives φf < 0 in the solid there (it takes part in the
    // pressure solve as liquid).
    for (double theta : {0.0, 30.0, 60.0, 89.0, 90.0})
        for (double h : {0.25, 1.0, 3.0})
            for (double wall : {-0.01, -1.0, -3.0})
                EXPECT_LT(contactAngleExtrapolation(-h, theta * kDeg, wall, 0.0), 0.0)
                    << "θ = " << theta << ", h = " << h << ", φf(wall) = " << wall;
}

// The stage on a grid: liquid fills the quarter {x < 0, y > −0.6 dx} at a half-space solid
// y < 0 with contact angle θ; φf is the exact distance to that quarter (what the particle
// SDF approximates). After the stage the zero set inside the solid, at depth h, sits at
// x = h cot θ (the interface continued at θ): checked on the rows 1–3 voxels deep.
double zeroCrossingX(const openvdb::FloatGrid& phi, const GridGeometry& g, int j, int k) {
    auto acc = phi.getConstAccessor();
    for (int i = 0; i + 1 < g.cells()[0]; ++i) {
        const double p0 = acc.getValue(openvdb::Coord(i, j, k));
        const double p1 = acc.getValue(openvdb::Coord(i + 1, j, k));
        if (p0 < 0 && p1 >= 0)
            return g.cellCenter(openvdb::Coord(i, j, k))[0] + g.dx() * p0 / (p0 - p1);
    }
    return std::nan("");
}

double worstContinuationError(double thetaDegrees, int smoothingIterations) {
    const double dx = 1e-4;
    const std::string yaml = fmt::format(R"(
domain: {{min: [-0.002, -0.001, -0.0005], max: [0.002, 0.001, 0.0005], dx: {0}}}
gravity: [0, 0, 0]
colliders:
  - half_space: {{point: [0, 0, 0], normal: [0, 1, 0], contact_angle: {1}}}
)",
                                         dx, thetaDegrees);
    const Scene scene = loadSceneFromString(yaml, "<contact-angle stage>");
    const GridGeometry g(scene.domain.min, scene.domain.max, dx);
    const SolidSet solids(scene.colliders, g);
    auto phiF = openvdb::FloatGrid::create(float(3 * dx));
    phiF->setTransform(g.transform());
    auto band = openvdb::MaskGrid::create(false);
    band->setTransform(g.transform());
    const openvdb::Coord n = g.cells();
    for (int i = 0; i < n[0]; ++i)
        for (int j = 0; j < n[1]; ++j)
            for (int k = 0; k < n[2]; ++k) {
                const openvdb::Coord c(i, j, k);
                const openvdb::Vec3d x = g.cellCenter(c);
                // The particle surface reaches 0.6 voxel into the wall beneath the liquid.
                const double bottom = -0.6 * dx;
                const double ox = std::max(x[0], 0.0), oy = std::max(bottom - x[1], 0.0);
                const double d =
                    (ox > 0 || oy > 0) ? std::hypot(ox, oy) : -std::min(-x[0], x[1] - bottom);
                band->tree().setValueOn(c);
                phiF->tree().setValue(c, float(std::clamp(d, -3 * dx, 3 * dx)));
            }
    phiF->setGridClass(openvdb::GRID_LEVEL_SET);
    ContactAngleParams p;
    p.smoothingIterations = smoothingIterations;
    const openvdb::FloatGrid::Ptr wet = extrapolateContactAngle(g, *phiF, solids, *band, p);
    double worst = 0;
    const int kMid = n[2] / 2;
    for (int j = n[1] / 2 - 3; j < n[1] / 2; ++j) {  // cell centres at y = −(m + ½) dx
        const double h = -g.cellCenter(openvdb::Coord(0, j, kMid))[1];
        const double expected = h / std::tan(thetaDegrees * kDeg);
        const double x0 = zeroCrossingX(*wet, g, j, kMid);
        worst = std::max(worst, std::abs(x0 - expected) / dx);
    }
    return worst;
}

TEST(ContactAngleStage, ContinuesTheInterfaceIntoTheSolidAtTheContactAngle) {
    // The construction and the redistancing alone place the continued interface within
    // 0.15 voxel of x = h cot θ.
    struct Case {
        double theta, bound;
    };
    for (const Case c : {Case{45, 0.15}, Case{60, 0.15}, Case{90, 0.15}}) {
        const double e0 = worstContinuationError(c.theta, /*smoothing=*/0);
        const double e1 = worstContinuationError(c.theta, /*smoothing=*/1);
        std::printf(
            "contact-angle continuation, theta %.0f: worst %.3f voxel unsmoothed, "
            "%.3f after one Gaussian pass\n",
            c.theta, e0, e1);
        EXPECT_LT(e0, c.bound) << "θ = " << c.theta;
        // The talk's Gaussian pass near the wall may bend the continuation by ≤ 0.1 voxel more.
        EXPECT_LT(e1, c.bound + 0.1) << "θ = " << c.theta;
    }
}

}  // namespace
}  // namespace capillary

namespace capillary {
namespace {

// A quarter hemisphere on a plate with θ = 90° (already its equilibrium shape).
std::string sessileQuarterScene(double theta, double dx) {
    return fmt::format(R"(
domain: {{min: [0, -0.0003, 0], max: [0.0026, 0.0018, 0.0026], dx: {1}, walls: free_slip}}
time: {{end: 0.02, fps: 500}}
gravity: [0, 0, 0]
fluid:
  surface_tension: 0.072
  bodies:
    - sphere: {{center: [0, 0, 0], radius: 0.001}}
colliders:
  - box: {{min: [-0.003, -0.001, -0.003], max: [0.003, 0.0, 0.003], contact_angle: {0}}}
)",
                       theta, dx);
}

TEST(ContactAngleStage, LeavesTheLiquidAwayFromTheSolidAsItWas) {
    // Beyond the smoothing band the wetted φf is the particle φf: same sign in every band
    // cell, values within the redistancing's round-off.
    Simulation sim(test::sceneFrom(sessileQuarterScene(90, 1e-4)));
    sim.substep(sim.nextTimeStep(1.0));
    const double dx = sim.geometry().dx();
    auto a = sim.fluidSdf().getConstAccessor();
    auto b = sim.wettedFluidSdf().getConstAccessor();
    int cells = 0, signs = 0;
    double worst = 0;
    for (auto it = sim.velocity().comp[0]->cbeginValueOn(); it; ++it) {
        const openvdb::Coord c = it.getCoord();
        if (!sim.geometry().insideDomain(c)) continue;
        if (sim.solids().phi(sim.geometry().cellCenter(c)) < 3 * dx) continue;
        ++cells;
        const float pa = a.getValue(c), pb = b.getValue(c);
        if ((pa < 0) != (pb < 0)) ++signs;
        worst = std::max(worst, std::abs(double(pa - pb)) / dx);
    }
    std::printf(
        "away from the plate: %d cells, %d of opposite sign, worst |difference| %.3g voxel\n",
        cells, signs, worst);
    EXPECT_GT(cells, 1000);
    EXPECT_EQ(signs, 0);
    EXPECT_LT(worst, 0.05);
}

// A quarter drop of radius 0.5 mm hovering `gapVoxels` above a plate of contact angle θ;
// `cfl` sets how far the band reaches beyond the particles (ceil(cfl) + 3 voxels).
std::string hoveringDropScene(double theta, double gapVoxels, double cfl) {
    const double dx = 1e-4, r = 5e-4, cy = gapVoxels * dx + r;
    return fmt::format(R"(
domain: {{min: [0, -0.0003, 0], max: [0.0008, {1}, 0.0008], dx: {2}, walls: free_slip}}
time: {{end: 0.01, fps: 100}}
gravity: [0, 0, 0]
fluid:
  surface_tension: 0.072
  bodies:
    - sphere: {{center: [0, {3}, 0], radius: {4}}}
colliders:
  - box: {{min: [-0.001, -0.001, -0.001], max: [0.002, 0.0, 0.002], contact_angle: {0}}}
solver: {{cfl: {5}}}
)",
                       theta, cy + r + 3 * dx, dx, cy, r, cfl);
}

TEST(ContactAngleStage, ReadsAirInTheWallBeneathADropThatDoesNotTouchIt) {
    // The stage sweeps φf only within 6 voxels of the band's voxels near a solid
    // (contact_angle.cpp) and clamps the solid voxels to ±6 dx. (1) A drop 2 voxels above
    // the plate: the band reaches into the plate, and the surface is inside the swept
    // region. Its wall row must read air, and beneath the drop (within 4 voxels of it) at
    // its distance to the drop, |x − c| − R, within ½ voxel (the seeding, the averaged
    // spheres and a first-order sweep; measured 0.44 at θ 45° and 90°): the drop touches
    // nothing, so nothing is continued. (2) 12 voxels above with cfl 10: the
    // band (13 voxels beyond the particles) reaches into the plate, but no surface is
    // within the region, so the sweeps have nothing to start from: every solid voxel must
    // read air at the clamp, not FastSweeping's unswept FLT_MAX. (3) 20 voxels above at
    // cfl 1 the band does not reach the plate: the wetted φf is the particle φf.
    struct Case {
        double gap, cfl;
    };
    for (const double theta : {45.0, 90.0}) {
        for (const Case c : {Case{2, 1}, Case{12, 10}, Case{20, 1}}) {
            Simulation sim(test::sceneFrom(hoveringDropScene(theta, c.gap, c.cfl)));
            const double dx = sim.geometry().dx();
            const double limit = (4 + 2) * dx;
            int solid = 0, wallRow = 0, airInWallRow = 0, atClamp = 0, changed = 0;
            double worst = 0;  // |wetted − distance to the drop| in the wall row, voxels
            const openvdb::Vec3d centre(0, c.gap * dx + 5e-4, 0);
            auto a = sim.fluidSdf().getConstAccessor();
            for (auto it = sim.wettedFluidSdf().cbeginValueOn(); it; ++it) {
                const openvdb::Coord v = it.getCoord();
                const double phiS = sim.solids().phi(sim.geometry().cellCenter(v));
                if (phiS > 0) continue;
                ++solid;
                if (std::abs(*it - limit) < 1e-6 * dx) ++atClamp;
                if (*it != a.getValue(v)) ++changed;
                if (phiS > -dx && sim.geometry().insideDomain(v)) {
                    ++wallRow;
                    if (*it > 0) ++airInWallRow;
                    const double drop = (sim.geometry().cellCenter(v) - centre).length() - 5e-4;
                    if (drop < 4 * dx) worst = std::max(worst, std::abs(*it - drop) / dx);
                }
            }
            std::printf(
                "hovering drop, theta %.0f, gap %.0f voxels, cfl %.0f: %d solid voxels "
                "(%d in the wall row, %d of them air; worst |wetted - distance to the drop| "
                "there %.3f voxel), %d at the clamp, %d changed\n",
                theta, c.gap, c.cfl, solid, wallRow, airInWallRow, worst, atClamp, changed);
            if (c.gap == 2) {
                EXPECT_GT(wallRow, 20) << "θ " << theta;
                EXPECT_EQ(airInWallRow, wallRow) << "θ " << theta;
                EXPECT_LT(worst, 0.5) << "θ " << theta;
            } else if (c.gap == 12) {
                EXPECT_GT(solid, 20) << "θ " << theta;
                EXPECT_EQ(atClamp, solid) << "θ " << theta;
            } else {
                EXPECT_EQ(solid, 0) << "θ " << theta;
                EXPECT_EQ(changed, 0) << "θ " << theta;
            }
            sim.substep(sim.nextTimeStep(1.0));  // and the substep runs on it
            EXPECT_TRUE(std::isfinite(sim.kineticEnergy())) << "θ " << theta << ", gap " << c.gap;
        }
    }
}

}  // namespace
}  // namespace capillary
