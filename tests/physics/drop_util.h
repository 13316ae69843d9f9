// Helpers for the surface-tension tests: drops simulated as one octant.
//
// A drop centred on the domain's lower corner is cut by three domain walls. Walls are
// free-slip solids and the fluid SDF is mirrored across them (levelset/fluid_sdf.h), so
// they are exact symmetry planes: the octant is the whole drop at 1/8 of the cost.
#pragma once

#include "physics_util.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace capillary::test {

constexpr double kWaterSigma = 0.072, kWaterRho = 1000;

// Zero gravity, water, surface tension on; `bodies` is the YAML list of fluid bodies.
inline std::string octantScene(double extent, double dx, const std::string& bodies,
                               const std::string& extra = "") {
    return fmt::format(R"(
domain: {{min: [0, 0, 0], max: [{0}, {0}, {0}], dx: {1}}}
time: {{end: 1.0, fps: 1000}}
gravity: [0, 0, 0]
fluid:
  surface_tension: {2}
  bodies:
{3}
{4}
)",
                       extent, dx, kWaterSigma, bodies, extra);
}

// n substeps at the scene's dt control (frames never shorten them).
inline void runSubsteps(Simulation& sim, int n,
                        const std::function<void(const SubstepStats&)>& each = {}) {
    for (int i = 0; i < n; ++i) {
        const SubstepStats s = sim.substep(sim.nextTimeStep(std::numeric_limits<double>::infinity()));
        if (each) each(s);
    }
}

// Mean pressure (Pa) over the fluid cells whose centres lie within `radius` of the origin.
inline double meanPressureWithin(const Simulation& sim, double radius) {
    double sum = 0;
    int n = 0;
    for (auto it = sim.pressure().cbeginValueOn(); it; ++it)
        if (sim.geometry().cellCenter(it.getCoord()).length() < radius) {
            sum += *it;
            ++n;
        }
    return n ? sum / n : std::nan("");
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
