// Velocity extrapolation (sim/velocity_extrapolation.h) beside a static concave solid
// edge: a floor y ≤ 4 mm and a wall z ≥ 12 mm, both on grid planes (1 mm voxels), water
// below a free surface at y = 10 mm.
//
// - A uniform stream is continued uniform into the solids: their faces' tangential
//   components keep its value, the normal ones take the solid's (0) — the free-slip
//   ghost of a Galilean flow.
// - Inside a solid a shear along it is mirrored, not continued: the free-slip ghost has
//   no normal gradient of the tangential velocity at the wall (zero shear stress).
// - Above the free surface the first layer continues a linear field exactly (a shear
//   u_x = s·y: the APIC angular momentum of a free ball depends on it).
#include "physics_util.h"

#include "capillary/geometry/solid_fractions.h"
#include "capillary/geometry/solid_set.h"
#include "capillary/grid/fluid_cell_index.h"
#include "capillary/sim/velocity_extrapolation.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

namespace capillary {
namespace {

constexpr double kDx = 1e-3;
constexpr double kSurface = 0.010;    // m, the free surface's height
constexpr double kFloorTop = 0.004;   // m, the floor's upper face (the first box)
constexpr double kWallFront = 0.012;  // m, the wall's front face (the second box)

Scene edgeScene() {
    return test::sceneFrom(fmt::format(R"(
domain: {{min: [0, 0, 0], max: [0.016, 0.016, 0.016], dx: {}}}
colliders:
  - box: {{min: [-0.01, -0.01, -0.01], max: [0.03, {}, 0.03]}}
  - box: {{min: [-0.01, -0.01, {}], max: [0.03, 0.03, 0.03]}}
)",
                                       kDx, kFloorTop, kWallFront));
}

struct EdgeSetup {
    Scene scene = edgeScene();
    GridGeometry g{scene.domain.min, scene.domain.max, scene.domain.dx};
    SolidSet solids{scene.colliders, g};
    openvdb::MaskGrid::Ptr band = openvdb::MaskGrid::create();
    openvdb::FloatGrid::Ptr phi = openvdb::FloatGrid::create(float(3 * kDx));
    std::array<openvdb::FloatGrid::Ptr, 3> weights;
    std::unique_ptr<FluidCellIndex> cells;

    EdgeSetup() {
        band->setTransform(g.transform());
        phi->setTransform(g.transform());
        const openvdb::Coord n = g.cells();
        band->tree().fill(openvdb::CoordBBox(openvdb::Coord(0), n - openvdb::Coord(1)), true);
        band->tree().voxelizeActiveTiles();
        for (auto it = band->cbeginValueOn(); it; ++it)
            phi->tree().setValue(it.getCoord(), float(g.cellCenter(it.getCoord())[1] - kSurface));
        weights = computeFaceWeights(g, solids, *band);
        cells = std::make_unique<FluidCellIndex>(FluidCellIndex::build(g, *phi, weights, *band));
    }
};

// The shear u_x = s·y (s in 1/s) on every x-face, then extrapolated (inviscid).
MacVelocity extrapolatedShear(const EdgeSetup& s, double shear) {
    MacVelocity u = MacVelocity::create(s.g, *s.band);
    for (auto it = u.comp[0]->beginValueOn(); it; ++it)
        it.setValue(float(shear * s.g.faceCenter(it.getCoord(), 0)[1]));
    extrapolateVelocity(s.g, s.solids, s.weights, *s.cells, 4, /*noSlip=*/false, u);
    return u;
}

// The largest |u_x − expected(c)| over the x-faces c = (i, j, k), 2 ≤ i < 14, 2 ≤ k < kEnd
// (clear of the domain's sides).
double worstInRow(const MacVelocity& u, int j, int kEnd,
                  const std::function<double(const openvdb::Coord&)>& expected) {
    auto acc = u.comp[0]->getConstAccessor();
    double worst = 0;
    for (int i = 2; i < 14; ++i)
        for (int k = 2; k < kEnd; ++k) {
            const openvdb::Coord c(i, j, k);
            worst = std::max(worst, std::abs(acc.getValue(c) - expected(c)));
        }
    return worst;
}

TEST(VelocityExtrapolation, AUniformStreamContinuesUniformIntoTheSolids) {
    // u = (U, 0, W) in the water: inside the (static) solids the tangential components
    // keep the stream's value and the normal ones are the solid's, 0.
    const EdgeSetup s;
    MacVelocity u = MacVelocity::create(s.g, *s.band);
    const double stream[3] = {0.5, 0.0, -0.25};
    for (int a = 0; a < 3; ++a)
        for (auto it = u.comp[a]->beginValueOn(); it; ++it) it.setValue(float(stream[a]));
    extrapolateVelocity(s.g, s.solids, s.weights, *s.cells, 4, /*noSlip=*/false, u);

    double worst = 0;
    int solidFaces = 0;
    for (int a = 0; a < 3; ++a) {
        auto w = s.weights[size_t(a)]->getConstAccessor();
        for (auto it = u.comp[a]->cbeginValueOn(); it; ++it) {
            const openvdb::Coord c = it.getCoord();
            const openvdb::Vec3d x = s.g.faceCenter(c, a);
            // Beneath the surface, off the domain's walls, within a voxel of the solid.
            if (w.getValue(c) > 0 || s.g.isWallFace(c, a) || x[1] > kSurface - 2 * kDx) continue;
            const double phi = s.solids.phi(x);
            if (phi > 0 || phi < -kDx) continue;
            // Normal: a y-face in the floor clear of the wall, a z-face in the wall above
            // the floor (the faces inside both take the nearer solid's normal).
            const bool normal = (a == 1 && x[2] < kWallFront) || (a == 2 && x[1] > kFloorTop);
            const double expected = normal ? 0.0 : stream[a];
            worst = std::max(worst, std::abs(it.getValue() - expected));
            ++solidFaces;
        }
    }
    std::printf("faces within a voxel inside the solids %d, largest error %.3e m/s\n", solidFaces,
                worst);
    ASSERT_GT(solidFaces, 300);
    EXPECT_LT(worst, 1e-6);
}

TEST(VelocityExtrapolation, InsideTheSolidsAShearAlongTheWallIsMirrored) {
    // u_x = s·y in the water above the floor (y > 4 mm): the floor's x-faces half a
    // voxel deep must read the water's value half a voxel above the floor, s·(y_floor +
    // dx/2), not the linear continuation s·(y_floor − dx/2).
    const EdgeSetup s;
    const double shear = 100.0;  // 1/s
    const MacVelocity u = extrapolatedShear(s, shear);
    const int j = int(std::floor(kFloorTop / kDx)) - 1;  // the row half a voxel deep
    const double mirrored = shear * (kFloorTop + 0.5 * kDx);
    const int kEnd = int(kWallFront / kDx) - 2;  // clear of the wall
    const double worst = worstInRow(u, j, kEnd, [&](const openvdb::Coord&) { return mirrored; });
    std::printf(
        "floor faces half a voxel deep: %d, largest error against the mirror %.3e m/s "
        "(mirror %.3f, linear continuation %.3f m/s)\n",
        12 * (kEnd - 2), worst, mirrored, shear * (kFloorTop - 0.5 * kDx));
    EXPECT_LT(worst, 1e-6);
}

TEST(VelocityExtrapolation, AboveTheFreeSurfaceALinearFieldContinues) {
    const EdgeSetup s;
    const double shear = 100.0;  // 1/s
    const MacVelocity u = extrapolatedShear(s, shear);
    // The x-faces one row above the surface, clear of the wall and the domain's sides.
    const int j = int(std::floor(kSurface / kDx));  // the first row of air cells
    const double worst = worstInRow(
        u, j, 10, [&](const openvdb::Coord& c) { return shear * s.g.faceCenter(c, 0)[1]; });
    std::printf("first air row: largest error of the continued shear %.3e m/s (values ~%.2f)\n",
                worst, shear * kSurface);
    EXPECT_LT(worst, 1e-5);
}

}  // namespace
}  // namespace capillary
