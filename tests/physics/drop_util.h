// Helpers for the surface-tension tests: drops simulated as one octant.
//
// A drop centred on the domain's lower corner is cut by three domain walls. The walls are
// exact symmetry planes (the velocity's ghost, the particles' images, φf mirrored across
// them; checked against the whole drop by test_symmetry_planes.cpp): the octant is the
// whole drop, seeded mirror-symmetrically, at 1/8 of the cost.
#pragma once

#include "physics_util.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace capillary::test {

constexpr double kWaterSigma = 0.072, kWaterRho = 1000;

// Zero gravity, water, surface tension on, domain [lo, hi]³; `bodies` is the YAML list
// of fluid bodies.
inline std::string dropScene(double lo, double hi, double dx, const std::string& bodies) {
    return fmt::format(R"(
domain: {{min: [{0}, {0}, {0}], max: [{1}, {1}, {1}], dx: {2}}}
time: {{end: 1.0, fps: 1000}}
gravity: [0, 0, 0]
fluid:
  surface_tension: {3}
  bodies:
{4}
)",
                       lo, hi, dx, kWaterSigma, bodies);
}

// The octant [0, extent]³ (its lower corner on the drop's centre).
inline std::string octantScene(double extent, double dx, const std::string& bodies) {
    return dropScene(0, extent, dx, bodies);
}

// n substeps at the scene's dt control (frames never shorten them).
inline void runSubsteps(Simulation& sim, int n,
                        const std::function<void(const SubstepStats&)>& each = {}) {
    for (int i = 0; i < n; ++i) {
        const SubstepStats s =
            sim.substep(sim.nextTimeStep(std::numeric_limits<double>::infinity()));
        if (each) each(s);
    }
}

// Mean pressure (Pa) over the fluid cells whose centres lie within `radius` of `centre`.
inline double meanPressureWithin(const Simulation& sim, double radius,
                                 const openvdb::Vec3d& centre = openvdb::Vec3d(0.0)) {
    double sum = 0;
    int n = 0;
    for (auto it = sim.pressure().cbeginValueOn(); it; ++it)
        if ((sim.geometry().cellCenter(it.getCoord()) - centre).length() < radius) {
            sum += *it;
            ++n;
        }
    return n ? sum / n : std::nan("");
}

// Centroid of the fluid cells (those holding a pressure).
inline openvdb::Vec3d fluidCellCentroid(const Simulation& sim) {
    openvdb::Vec3d c(0.0);
    int n = 0;
    for (auto it = sim.pressure().cbeginValueOn(); it; ++it, ++n)
        c += sim.geometry().cellCenter(it.getCoord());
    return n ? c / double(n) : c;
}

// Distance from the origin to the φf = 0 crossing along `axis`, on the column of cells
// next to the origin (their centres ½ voxel off the axis).
inline double surfaceExtent(const Simulation& sim, int axis) {
    const GridGeometry& g = sim.geometry();
    auto acc = sim.fluidSdf().getConstAccessor();
    for (int j = 0; j + 1 < g.cells()[axis]; ++j) {
        openvdb::Coord a(0), b(0);
        a[axis] = j;
        b[axis] = j + 1;
        const double pa = acc.getValue(a), pb = acc.getValue(b);
        if (pa < 0 && pb >= 0) return g.cellCenter(a)[axis] + g.dx() * pa / (pa - pb);
    }
    return std::nan("");
}

// Radius of the sphere with the octant's fluid volume × 8.
inline double volumeRadius(double octantVolume) {
    return std::cbrt(3 * 8 * octantVolume / (4 * M_PI));
}

// The non-dimensional spurious-current speed U* = |u|max √(ρD/σ) of a drop of diameter D.
inline double spuriousCurrent(double maxSpeed, double diameter) {
    return maxSpeed * std::sqrt(kWaterRho * diameter / kWaterSigma);
}

}  // namespace capillary::test
