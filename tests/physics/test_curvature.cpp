// Curvature of a level set (levelset/curvature.h) against spheres and cylinders.
//
// References: the default, a paraboloid fitted to the interface crossings within 2 voxels
// and refitted less the quartic its Hessian implies (levelset/curvature.h), measures the
// surface's own curvature, so every cell within one voxel of a sphere of radius R must
// read 2/R (1/R for a cylinder, −1/R for a concave one, the meniscus). The paraboloid
// alone is biased by O((dx/R)²): +2.2% at R = 8 voxels, +0.56% at 16, +1.7% on the
// cylinder, +2.0% on the concave cylinder of 7 voxels; with the quartic (measured
// 2026-12-17) +0.05%, +0.04%, +0.09%, −0.04%, every cell within 2.7% (the crossings'
// linear interpolation). Asserted: the mean within 1% and every cell within 4% at R = 8
// and 16, the same for the cylinders and at R = 8 beside a domain wall where φ is known
// only inside the domain (the fit reads the mirror image) — the uncorrected paraboloid
// fails the 1% at 8 voxels. Central differences (fit_radius 0) measure the level set
// through the cell, a sphere of radius R + φ for an exact distance: κ = 2/(R + φ) there,
// within 1% on average and 3% everywhere (truncation error O(dx²/R²)). The clamp must
// bound |κ| at limit/dx. Streams and droplets thinner than the fit's reach get the
// differences, and must read convex and within 25% (ThinStreamsAndDropletsStayConvex).
// Across a wetting wall (the ghosts' shear, levelset/fluid_sdf.h) the fit also reports the
// normal curvature in the direction across the wall: 1/R for a cylinder lying on the wall
// or a sphere cut by it, 0 for a cylinder standing on it (its axis is that direction);
// measured at R = 8 voxels (2026-12-18) mean 1.0072/R over [0.974, 1.064]/R (lying),
// 1.0042/R over [0.968, 1.102]/R (sphere; the extremes 2 voxels off the surface), and
// within 0.002/R of 0 (standing). Asserted: the mean within 2% of 1/R, every cell within
// 12%, and within 0.05/R of 0 for the standing cylinder.
#include "capillary/levelset/curvature.h"

#include "capillary/core/scene.h"
#include "capillary/geometry/solid_set.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <openvdb/tools/ChangeBackground.h>

#include <cmath>

using namespace capillary;

namespace {

// The exact distance to a sphere (axis < 0) or to a cylinder along `axis`, radius R.
// With `domainOnly`, cells outside the domain read as air (background), as a particle
// SDF's do beyond the ~2 voxels its mirror images reach.
openvdb::FloatGrid::Ptr exactSdf(const GridGeometry& g, double R, int axis,
                                 const openvdb::Vec3d& centre = openvdb::Vec3d(0.0),
                                 bool domainOnly = false) {
    const double dx = g.dx();
    auto phi = openvdb::FloatGrid::create(float(3 * dx));
    phi->setTransform(g.transform());
    phi->setGridClass(openvdb::GRID_LEVEL_SET);
    auto acc = phi->getAccessor();
    const openvdb::Coord n = g.cells();
    for (int i = -2; i < n[0] + 2; ++i)
        for (int j = -2; j < n[1] + 2; ++j)
            for (int k = -2; k < n[2] + 2; ++k) {
                openvdb::Vec3d x = g.transform()->indexToWorld(openvdb::Coord(i, j, k)) - centre;
                if (axis >= 0) x[axis] = 0;
                const double d = x.length() - R;
                if (domainOnly && !g.insideDomain({i, j, k}))
                    acc.setValueOff({i, j, k}, float(3 * dx));
                else if (std::abs(d) < 3 * dx)
                    acc.setValue({i, j, k}, float(d));
                else
                    acc.setValueOff({i, j, k}, float(d < 0 ? -3 * dx : 3 * dx));
            }
    return phi;
}

struct Stats {
    double mean = 0, maxRelErr = 0, least = 1e30;  // least: the smallest κ/expected
    int n = 0;
};

// κ against (dimension)/(R + φ) over the cells within one voxel of the surface whose
// coordinate along `axis` (a cylinder's) is within `axialCells` of 0.
// With `atSurface` the expectation is the surface's own dimension/R (averaged κ).
Stats compare(const openvdb::FloatGrid& phi, const openvdb::FloatGrid& kappa, double dx, double R,
              double dimension, int axis = -1, int axialCells = 0, bool atSurface = false) {
    Stats s;
    auto k = kappa.getConstAccessor();
    for (auto it = phi.cbeginValueOn(); it; ++it) {
        if (std::abs(*it) >= dx) continue;
        if (axis >= 0 &&
            std::abs(kappa.transform().indexToWorld(it.getCoord())[axis]) > axialCells * dx)
            continue;
        const double expected = dimension / (atSurface ? R : R + *it);
        float v = 0;
        EXPECT_TRUE(k.probeValue(it.getCoord(), v)) << "no curvature at " << it.getCoord();
        s.mean += v / expected;
        s.maxRelErr = std::max(s.maxRelErr, std::abs(v / expected - 1));
        s.least = std::min(s.least, v / expected);
        ++s.n;
    }
    s.mean /= std::max(1, s.n);
    return s;
}

GridGeometry geometryAround(double halfExtent, double dx) {
    return GridGeometry({-halfExtent, -halfExtent, -halfExtent},
                        {halfExtent, halfExtent, halfExtent}, dx);
}

}  // namespace

TEST(Curvature, SphereIsTwoOverR) {
    const double dx = 1e-4;
    for (int i = 0; i < 2; ++i) {
        const double R = (8 << i) * dx;
        const GridGeometry g = geometryAround(R + 4 * dx, dx);
        const auto phi = exactSdf(g, R, -1, openvdb::Vec3d(0.3 * dx, 0.1 * dx, 0));
        const auto kappa = computeCurvature(g, *phi, {});
        const Stats s = compare(*phi, *kappa, dx, R, 2, -1, 0, /*atSurface=*/true);
        std::printf(
            "sphere R = %d dx, fitted: mean kappa/(2/R) = %.4f, max error %.2f%% over %d cells\n",
            8 << i, s.mean, 100 * s.maxRelErr, s.n);
        ASSERT_GT(s.n, 100);
        EXPECT_NEAR(s.mean, 1.0, 0.01);
        EXPECT_LT(s.maxRelErr, 0.04);
    }
}

TEST(Curvature, DifferencesAreTheLevelSetsCurvature) {
    const double dx = 1e-4, R = 8 * dx;
    const GridGeometry g = geometryAround(12 * dx, dx);
    const auto phi = exactSdf(g, R, -1, openvdb::Vec3d(0.3 * dx, 0.1 * dx, 0));
    CurvatureParams p;
    p.fitRadius = 0;
    const auto kappa = computeCurvature(g, *phi, p);
    const Stats s = compare(*phi, *kappa, dx, R, 2);
    std::printf(
        "sphere R = 8 dx, differences: mean kappa/(2/(R+phi)) = %.4f, max error %.2f%% over %d "
        "cells\n",
        s.mean, 100 * s.maxRelErr, s.n);
    ASSERT_GT(s.n, 100);
    EXPECT_NEAR(s.mean, 1.0, 0.01);
    EXPECT_LT(s.maxRelErr, 0.03);
}

TEST(Curvature, FitBesideADomainWallReadsTheMirrorImage) {
    // An octant: the sphere centred on the domain's corner, φ unknown (air) beyond it.
    const double dx = 1e-4, R = 8 * dx;
    const GridGeometry g({0, 0, 0}, {12 * dx, 12 * dx, 12 * dx}, dx);
    const auto phi = exactSdf(g, R, -1, openvdb::Vec3d(0.0), /*domainOnly=*/true);
    const auto kappa = computeCurvature(g, *phi, {});
    // Only the cells inside the domain carry curvature the pressure uses.
    Stats s;
    auto k = kappa->getConstAccessor();
    for (auto it = phi->cbeginValueOn(); it; ++it) {
        if (std::abs(*it) >= dx || !g.insideDomain(it.getCoord())) continue;
        const double v = k.getValue(it.getCoord()) / (2 / R);
        s.mean += v;
        s.maxRelErr = std::max(s.maxRelErr, std::abs(v - 1));
        ++s.n;
    }
    s.mean /= std::max(1, s.n);
    std::printf(
        "octant R = 8 dx, fitted: mean kappa/(2/R) = %.4f, max error %.2f%% over %d cells\n",
        s.mean, 100 * s.maxRelErr, s.n);
    ASSERT_GT(s.n, 50);
    EXPECT_NEAR(s.mean, 1.0, 0.01);
    EXPECT_LT(s.maxRelErr, 0.04);
}

TEST(Curvature, CylinderIsOneOverR) {
    const double dx = 1e-4, R = 8 * dx;
    const GridGeometry g = geometryAround(12 * dx, dx);
    const auto phi = exactSdf(g, R, /*axis=*/2);
    const auto kappa = computeCurvature(g, *phi, {});
    const Stats s =
        compare(*phi, *kappa, dx, R, 1, /*axis=*/2, /*axialCells=*/10, /*atSurface=*/true);
    std::printf("cylinder R = 8 dx, fitted: mean kappa/(1/R) = %.4f, max error %.2f%%\n", s.mean,
                100 * s.maxRelErr);
    ASSERT_GT(s.n, 100);
    EXPECT_NEAR(s.mean, 1.0, 0.01);
    EXPECT_LT(s.maxRelErr, 0.04);
}

// The meniscus of a 45° slot 10 cells across: the liquid outside a cylinder of 7 voxels.
TEST(Curvature, ConcaveCylinderIsMinusOneOverR) {
    const double dx = 1e-4, R = 7 * dx;
    const GridGeometry g = geometryAround(12 * dx, dx);
    auto phi = exactSdf(g, R, /*axis=*/2);
    for (auto it = phi->beginValueOn(); it; ++it) it.setValue(-*it);
    openvdb::tools::changeBackground(phi->tree(), -phi->background());
    const auto kappa = computeCurvature(g, *phi, {});
    const Stats s =
        compare(*phi, *kappa, dx, -R, 1, /*axis=*/2, /*axialCells=*/10, /*atSurface=*/true);
    std::printf("concave cylinder R = 7 dx, fitted: mean kappa/(-1/R) = %.4f, max error %.2f%%\n",
                s.mean, 100 * s.maxRelErr);
    ASSERT_GT(s.n, 100);
    EXPECT_NEAR(s.mean, 1.0, 0.01);
    EXPECT_LT(s.maxRelErr, 0.04);
}

TEST(Curvature, ClampedAtLimitOverDx) {
    // A sphere of half a voxel: κ = 4/dx unclamped, bounded by limit/dx.
    const double dx = 1e-4;
    const GridGeometry g = geometryAround(6 * dx, dx);
    const auto phi = exactSdf(g, 0.5 * dx, -1);
    CurvatureParams p;
    p.limit = 1.5;
    const auto kappa = computeCurvature(g, *phi, p);
    double maxAbs = 0;
    for (auto it = kappa->cbeginValueOn(); it; ++it)
        maxAbs = std::max(maxAbs, double(std::abs(*it)));
    EXPECT_LE(maxAbs, 1.5 / dx * (1 + 1e-6));
    EXPECT_GE(maxAbs, 1.5 / dx * (1 - 1e-6));  // the clamp is reached: unclamped is 4/dx
}

TEST(Curvature, SmoothingKeepsSphereCurvature) {
    // One Gaussian pass moves the surface inward by ~dx²/R: κ rises by a few per cent at
    // R = 8 dx, never enough to change the sign or the order of magnitude.
    const double dx = 1e-4, R = 8 * dx;
    const GridGeometry g = geometryAround(12 * dx, dx);
    const auto phi = exactSdf(g, R, -1);
    CurvatureParams p;
    p.smoothingIterations = 1;
    p.fitRadius = 0;
    const auto kappa = computeCurvature(g, *phi, p);
    const Stats s = compare(*phi, *kappa, dx, R, 2);
    std::printf(
        "sphere R = 8 dx, 1 smoothing pass: mean kappa/(2/(R+phi)) = %.4f, max error %.2f%%\n",
        s.mean, 100 * s.maxRelErr);
    EXPECT_NEAR(s.mean, 1.0, 0.05);
}

namespace {

// κ⊥ (levelset/curvature.h) on the cells it is given for a wetting half-space y ≥ −3 dx
// cutting the exact SDF `phi`, in units of 1/R: {mean, least, largest, cells}.
struct AcrossStats {
    double mean = 0, least = INFINITY, largest = -INFINITY;
    int n = 0;
};

AcrossStats curvatureAcrossTheWall(const GridGeometry& g, const openvdb::FloatGrid& phi, double R,
                                   const CurvatureParams& params = {}) {
    const double dx = g.dx();
    const std::string yaml = fmt::format(R"(
domain: {{min: [{0}, {0}, {0}], max: [{1}, {1}, {1}], dx: {2}}}
colliders:
  - half_space: {{point: [0, {3}, 0], normal: [0, 1, 0], contact_angle: 45}}
)",
                                         g.min()[0], -g.min()[0], dx, -3 * dx);
    const Scene scene = loadSceneFromString(yaml, "<curvature across a wall>");
    const SolidSet solids(scene.colliders, g);
    openvdb::FloatGrid::Ptr across;
    computeCurvature(g, phi, params, &solids, &across);
    AcrossStats s;
    if (!across) return s;
    for (auto it = across->cbeginValueOn(); it; ++it) {
        const double v = *it * R;
        s.mean += v, s.least = std::min(s.least, v), s.largest = std::max(s.largest, v), ++s.n;
    }
    s.mean /= std::max(1, s.n);
    return s;
}

}  // namespace

TEST(Curvature, AcrossAWallIsTheNormalCurvaturePerpendicularToTheContactLine) {
    // Exact shapes of radius R cut by a wetting wall: κ⊥ = 1/R across the contact line of
    // a cylinder lying on the wall and of a sphere, 0 for a cylinder standing on it. From
    // the paraboloid fit (the default) and from the central differences (fit_radius 0, and
    // wherever the fit does not run): both are the ghosts' correction (fluid_sdf.h).
    const double dx = 1e-4, R = 8 * dx;
    const GridGeometry g = geometryAround(12 * dx, dx);
    struct Shape {
        const char* name;
        int axis;
        double expected;
    };
    for (const int fitRadius : {2, 0}) {
        CurvatureParams params;
        params.fitRadius = fitRadius;
        for (const Shape& shape :
             {Shape{"cylinder lying on the wall", 2, 1.0}, Shape{"sphere cut by the wall", -1, 1.0},
              Shape{"cylinder standing on the wall", 1, 0.0}}) {
            const auto phi = exactSdf(g, R, shape.axis, openvdb::Vec3d(0.3 * dx, 0.1 * dx, 0));
            const AcrossStats s = curvatureAcrossTheWall(g, *phi, R, params);
            std::printf(
                "%s, R = 8 dx, fit radius %d: kappa_perp R mean %.4f (exact %.0f), "
                "range [%.4f, %.4f] over %d cells\n",
                shape.name, fitRadius, s.mean, shape.expected, s.least, s.largest, s.n);
            ASSERT_GT(s.n, 50) << shape.name;
            if (shape.expected == 0) {
                EXPECT_LT(std::max(-s.least, s.largest), 0.05)
                    << shape.name << ", fit radius " << fitRadius;
            } else {
                EXPECT_NEAR(s.mean, shape.expected, 0.02)
                    << shape.name << ", fit radius " << fitRadius;
                EXPECT_GT(s.least, shape.expected - 0.12)
                    << shape.name << ", fit radius " << fitRadius;
                EXPECT_LT(s.largest, shape.expected + 0.12)
                    << shape.name << ", fit radius " << fitRadius;
            }
        }
    }
}

// Streams and droplets thinner than the fit's reach (radius + 1 = 3 voxels): the surface
// is no height over its tangent plane across the stencil, so the differences stand. The
// fit refitted less its quartic read a cylinder of 1.5 voxels at 0.66/R and a sphere of
// 1 voxel at −0.42·2/R on average, some cells concave (measured 2026-12-24, before the
// cut-over); the differences read 0.90–1.22/R (cylinders) and 0.69–1.00·2/R (spheres)
// from 1 to 3 voxels. Asserted: every cell convex (κ > 0) from 1 voxel up, the mean
// within 25% of the shape's curvature from 1.5 voxels up, and from 4 voxels (the fit's
// again) within 1%.
TEST(Curvature, ThinStreamsAndDropletsStayConvex) {
    const double dx = 1e-4;
    for (double Rv : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0}) {
        for (int axis : {2, -1}) {
            const double R = Rv * dx, dimension = axis < 0 ? 2 : 1;
            const GridGeometry g = geometryAround(12 * dx, dx);
            const auto phi = exactSdf(g, R, axis);
            const auto kappa = computeCurvature(g, *phi, {});
            const Stats st = compare(*phi, *kappa, dx, R, dimension, axis, /*axialCells=*/8,
                                     /*atSurface=*/true);
            const double mean = st.mean, least = st.least;
            const int n = st.n;
            const char* shape = axis < 0 ? "sphere" : "cylinder";
            std::printf("%s R = %.1f dx: %d cells, mean kappa R/%g = %.3f, least %.3f\n", shape, Rv,
                        n, dimension, mean, least);
            ASSERT_GT(n, 20) << shape << " R = " << Rv;
            EXPECT_GT(least, 0.0) << shape << " R = " << Rv << " dx";
            if (Rv >= 1.5)
                EXPECT_NEAR(mean, 1.0, Rv >= 4 ? 0.01 : 0.25) << shape << " R = " << Rv << " dx";
        }
    }
}
