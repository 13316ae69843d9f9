#include "capillary/levelset/curvature.h"

#include <Eigen/Dense>
#include <openvdb/tools/Filter.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/tree/LeafManager.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace capillary {

namespace {

// ∇·(∇φ/|∇φ|) at c by second-order central differences, in 1/m. Differences are taken
// of φ/dx in double precision (OpenVDB's ISMeanCurvature works in the grid's float type
// and gives up on |∇φ|² below float tolerance, which world-unit SDFs at sub-millimetre
// voxels are). Returns 0 where the gradient vanishes.
// With `wallNormal`, also the normal curvature across that wall into *acrossWall, same
// sign (positive convex): k = eᵀ(∇∇φ)e / |∇φ| of the level set through c (e the wall
// normal's part in the plane normal to ∇φ; 0 where that part is under 0.1, a surface
// nearly parallel to the wall), carried to the surface φ = 0 as k / (1 − φ k) — exact
// along a principal direction, the offset surfaces' curvatures being 1/(1/k − φ); so it
// is, as the fit's, the curvature at the surface point nearest c.
double meanCurvatureSum(const openvdb::FloatGrid::ConstAccessor& acc, const openvdb::Coord& c,
                        double dx, const openvdb::Vec3d* wallNormal = nullptr,
                        double* acrossWall = nullptr) {
    auto f = [&](int i, int j, int k) { return double(acc.getValue(c.offsetBy(i, j, k))) / dx; };
    const double f0 = f(0, 0, 0);
    const double fx = 0.5 * (f(1, 0, 0) - f(-1, 0, 0));
    const double fy = 0.5 * (f(0, 1, 0) - f(0, -1, 0));
    const double fz = 0.5 * (f(0, 0, 1) - f(0, 0, -1));
    const double fxx = f(1, 0, 0) - 2 * f0 + f(-1, 0, 0);
    const double fyy = f(0, 1, 0) - 2 * f0 + f(0, -1, 0);
    const double fzz = f(0, 0, 1) - 2 * f0 + f(0, 0, -1);
    const double fxy = 0.25 * (f(1, 1, 0) - f(1, -1, 0) - f(-1, 1, 0) + f(-1, -1, 0));
    const double fxz = 0.25 * (f(1, 0, 1) - f(1, 0, -1) - f(-1, 0, 1) + f(-1, 0, -1));
    const double fyz = 0.25 * (f(0, 1, 1) - f(0, 1, -1) - f(0, -1, 1) + f(0, -1, -1));
    const double g2 = fx * fx + fy * fy + fz * fz;
    if (acrossWall) *acrossWall = 0;
    if (g2 < 1e-12) return 0.0;
    const double gl = std::sqrt(g2);
    if (wallNormal && acrossWall) {
        const openvdb::Vec3d n(fx / gl, fy / gl, fz / gl);
        openvdb::Vec3d e = *wallNormal - wallNormal->dot(n) * n;
        if (e.length() >= 0.1) {
            e.normalize();
            const double k = (fxx * e[0] * e[0] + fyy * e[1] * e[1] + fzz * e[2] * e[2] +
                              2 * (fxy * e[0] * e[1] + fxz * e[0] * e[2] + fyz * e[1] * e[2])) /
                             gl;  // per voxel
            *acrossWall = k / std::max(1 - f0 / gl * k, 0.25) / dx;
        }
    }
    const double num = fxx * (fy * fy + fz * fz) + fyy * (fx * fx + fz * fz) +
                       fzz * (fx * fx + fy * fy) -
                       2 * (fx * fy * fxy + fx * fz * fxz + fy * fz * fyz);
    return num / (g2 * gl) / dx;
}

// An interface crossing in the fit's frame (u, v in voxels) and its weight.
struct Crossing {
    double u, v, w;
};

// κ at c from a weighted least-squares paraboloid through the interface crossings (see the
// header): h(u, v) = a + b u + c v + d u² + e uv + f v² in the frame (t1, t2, n) at c, n the
// normal ∇φ/|∇φ| there; κ is the paraboloid's mean curvature at u = v = 0 (the surface
// point nearest c), −[(1 + h_v²) h_uu − 2 h_u h_v h_uv + (1 + h_u²) h_vv] / (1 + h_u² + h_v²)^{3/2},
// positive where the fluid is convex (h falls away from the outward normal). Weights: a
// squared tent (1 − |x_Γ − c|/(radius + 1))². False (κ left to the differences) with
// fewer than 10 crossings or a fit too ill-conditioned to trust (a sheet's two sides, a
// droplet of a few voxels).
// With `wallNormal`, also the normal curvature of the paraboloid in the direction across
// that wall (the wall normal's part in the tangent plane; 0 where the surface is nearly
// parallel to the wall), same sign convention, into *acrossWall.
bool fittedCurvature(const GridGeometry& g, const openvdb::FloatGrid::ConstAccessor& p,
                     const openvdb::Coord& c, int radius, double dx, double* kappa,
                     const openvdb::Vec3d* wallNormal = nullptr, double* acrossWall = nullptr) {
    using openvdb::Coord;
    using openvdb::Vec3d;
    // φ on the cube of cells the fit reads (radius + 1 each way, for the edges), once.
    // φf is symmetric about the domain walls (fluid_sdf.h mirrors the particles), but only
    // a few voxels deep: cells beyond a wall are read at their mirror image inside.
    constexpr int kMaxSide = 2 * 4 + 3;  // fit_radius ≤ 4 (scene_schema.cpp)
    const int side = 2 * radius + 3, lo = -radius - 1;
    if (side > kMaxSide) return false;
    double cube[kMaxSide][kMaxSide][kMaxSide];
    for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j)
            for (int l = 0; l < side; ++l) {
                // The edges below leave the cube's rim along one axis at most.
                const int rim = (i == 0 || i == side - 1) + (j == 0 || j == side - 1) +
                                (l == 0 || l == side - 1);
                if (rim > 1) continue;
                cube[i][j][l] =
                    double(p.getValue(g.mirrorInside(c.offsetBy(lo + i, lo + j, lo + l))));
            }
    auto at = [&](int i, int j, int l) { return cube[i - lo][j - lo][l - lo]; };
    Vec3d n(at(1, 0, 0) - at(-1, 0, 0), at(0, 1, 0) - at(0, -1, 0), at(0, 0, 1) - at(0, 0, -1));
    if (n.length() < 1e-12 * dx) return false;
    n.normalize();
    const Vec3d t1 = (std::abs(n[0]) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0)).cross(n).unitSafe();
    const Vec3d t2 = n.cross(t1);
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
    int count = 0;
    thread_local std::vector<Crossing> crossings;
    crossings.clear();
    // The crossings on the cube's edges within the tent (|d| < radius + 1): along a, the
    // edges from −radius − 1 to radius + 1, so that the set is its own mirror image (with
    // the edges from −radius only, the fit would lean towards +a and a whole drop's κ
    // would differ between mirror cells).
    for (int a = 0; a < 3; ++a) {
        const Coord e(a == 0, a == 1, a == 2);
        for (int i = -radius - e[0]; i <= radius; ++i)
            for (int j = -radius - e[1]; j <= radius; ++j)
                for (int l = -radius - e[2]; l <= radius; ++l) {
                    const double pn = at(i, j, l), pm = at(i + e[0], j + e[1], l + e[2]);
                    if ((pn < 0) == (pm < 0)) continue;
                    Vec3d d(i, j, l);
                    d[a] += pn / (pn - pm);
                    const double tent = 1 - d.length() / (radius + 1);
                    if (tent <= 0) continue;
                    const double w = tent * tent;
                    const double u = d.dot(t1), v = d.dot(t2), h = d.dot(n);
                    Eigen::Matrix<double, 6, 1> b;
                    b << 1, u, v, u * u, u * v, v * v;
                    A.selfadjointView<Eigen::Lower>().rankUpdate(b, w);
                    rhs += w * h * b;
                    crossings.push_back({u, v, w});
                    ++count;
                }
    }
    if (count < 10) return false;
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(A.selfadjointView<Eigen::Lower>());
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || ldlt.rcond() < 1e-8) return false;
    Eigen::Matrix<double, 6, 1> x = ldlt.solve(rhs);
    // A surface is a height over its tangent plane only out to its own radius: a stream
    // or droplet of radius R < radius + 1 voxels has crossings on its far side in the
    // stencil, and the quartic's series, (ρ/R)⁴ there, is no longer small: on such shapes
    // the refit reads far low (a convex droplet of 1 voxel as concave) and the paraboloid
    // alone far high. So where the first fit's largest principal curvature times the reach
    // is ≥ 1 the differences stand (−31% … +22% there, convex;
    // tests/physics/test_curvature.cpp, ThinStreamsAndDropletsStayConvex).
    {
        const double mid = x[3] + x[5],
                     dev = std::hypot(x[3] - x[5], x[4]);  // eigenvalues of H: mid ± dev
        if ((std::abs(mid) + dev) * (radius + 1) >= 1) return false;
    }
    // The quartic a sphere or a cylinder adds to the paraboloid, h = ½ ρᵀHρ + (ρᵀHρ)(ρᵀH²ρ)/8
    // (exact to fourth order for both), from the first fit's Hessian H: the crossings'
    // heights less it, refitted with the same matrix (see the header).
    {
        const double Huu = 2 * x[3], Huv = x[4], Hvv = 2 * x[5];
        Eigen::Matrix<double, 6, 1> r = rhs;
        for (const Crossing& q : crossings) {
            const double Hu = Huu * q.u + Huv * q.v, Hv = Huv * q.u + Hvv * q.v;  // Hρ
            const double quartic = (q.u * Hu + q.v * Hv) * (Hu * Hu + Hv * Hv) / 8;
            Eigen::Matrix<double, 6, 1> b;
            b << 1, q.u, q.v, q.u * q.u, q.u * q.v, q.v * q.v;
            r -= q.w * quartic * b;
        }
        x = ldlt.solve(r);
    }
    const double hu = x[1], hv = x[2], huu = 2 * x[3], huv = x[4], hvv = 2 * x[5];
    const double slope = std::pow(1 + hu * hu + hv * hv, 1.5);
    *kappa = -((1 + hv * hv) * huu - 2 * hu * hv * huv + (1 + hu * hu) * hvv) / slope / dx;
    if (wallNormal) {
        double eu = wallNormal->dot(t1), ev = wallNormal->dot(t2);
        const double e = std::hypot(eu, ev);
        if (e < 0.1) {
            *acrossWall = 0;
        } else {
            eu /= e, ev /= e;
            *acrossWall = -(huu * eu * eu + 2 * huv * eu * ev + hvv * ev * ev) / slope / dx;
        }
    }
    return true;
}

}  // namespace

openvdb::FloatGrid::Ptr computeCurvature(const GridGeometry& g, const openvdb::FloatGrid& phi,
                                         const CurvatureParams& params, const SolidSet* wetting,
                                         openvdb::FloatGrid::Ptr* acrossWalls) {
    using namespace openvdb;
    const double dx = g.dx();
    const FloatGrid* source = &phi;
    FloatGrid::Ptr smoothed;
    if (params.smoothingIterations > 0) {
        smoothed = phi.deepCopy();
        tools::Filter<FloatGrid> filter(*smoothed);
        filter.mean(/*width=*/1, params.smoothingIterations);
        source = smoothed.get();
    }

    FloatGrid::Ptr kappa = FloatGrid::create(0.f);
    kappa->setTransform(g.transform());
    kappa->setName("curvature");
    kappa->tree().topologyUnion(source->tree());
    kappa->tree().voxelizeActiveTiles();
    const float near = float(2 * dx);
    const float kMax = float(params.limit / dx);
    // κ⊥ at the cells whose centres lie within (−1, reach + 1) voxels of a wetting wall:
    // the cells of the particles that have ghosts (φs ∈ [0, reach), the centre within
    // √3/2 voxel of the particle).
    const double wallReach = (params.wallReachVoxels + 1) * dx;
    // The differences' κ⊥ only where their diagonal neighbours (√2 voxels) stay inside
    // φf's narrow band (its background is the band's half width): 1.59 voxels for 3.
    const float differencesReach = float(std::abs(phi.background()) - std::sqrt(2.0) * dx);
    FloatGrid::Ptr across;
    if (wetting && acrossWalls) {
        across = FloatGrid::create(0.f);
        across->setTransform(g.transform());
        across->setName("curvature_across_walls");
        across->tree().topologyUnion(kappa->tree());
    }
    tree::LeafManager<FloatTree> leaves(kappa->tree());
    leaves.foreach ([&](FloatTree::LeafNodeType& leaf, size_t) {
        auto acc = source->getConstAccessor();
        std::optional<FloatGrid::Accessor> out;
        if (across) out.emplace(across->getAccessor());
        for (auto it = leaf.beginValueOn(); it; ++it) {
            const Coord c = it.getCoord();
            if (std::abs(acc.getValue(c)) >= near) {
                leaf.setValueOff(it.pos(), 0.f);
                if (out) out->setValueOff(c, 0.f);
                continue;
            }
            // The fit where the pressure reads κ: the cells on either side of a crossing,
            // all within a voxel of the surface; the differences beyond (kept for the
            // output's curvature grid and the clamp's reach). Beside a wetting wall, out to
            // 2 voxels from the surface, the same fit (or, where it does not run, the same
            // differences) also gives κ across the wall, for the ghosts (fluid_sdf.h).
            const bool read = std::abs(acc.getValue(c)) < float(dx);
            std::optional<openvdb::Vec3d> wallNormal;
            if (out) {
                const openvdb::Vec3d x = g.cellCenter(c);
                const double ps = wetting->phi(x);
                if (g.insideDomain(c) && ps > -dx && ps < wallReach &&
                    !std::isnan(wetting->contactAngle(x)))
                    wallNormal = wetting->normal(x, 0.5 * dx);
            }
            const bool fit = params.fitRadius > 0 && (read || wallNormal);
            double k = 0, kw = 0;
            const openvdb::Vec3d* n = wallNormal ? &*wallNormal : nullptr;
            const bool fitted = fit && fittedCurvature(g, acc, c, params.fitRadius, dx, &k, n, &kw);
            const bool differencesAcross =
                n && !fitted && std::abs(acc.getValue(c)) < differencesReach;
            if (!fitted || !read) {
                double kd = 0;
                k = meanCurvatureSum(acc, c, dx, differencesAcross ? n : nullptr, &kd);
                if (differencesAcross) kw = kd;
            }
            if (n && (fitted || differencesAcross))
                out->setValue(c, std::clamp(float(kw), -kMax, kMax));
            else if (out)
                out->setValueOff(c, 0.f);
            it.setValue(std::clamp(float(k), -kMax, kMax));
        }
    });
    if (across) {
        tools::pruneInactive(across->tree());
        *acrossWalls = across;
    }
    return kappa;
}

}  // namespace capillary
