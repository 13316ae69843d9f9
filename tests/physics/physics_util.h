// Helpers shared by the physics tests: scenes from YAML text, running to a time.
#pragma once

#include "capillary/core/scene.h"
#include "capillary/sim/simulation.h"

#include <cmath>
#include <cstdlib>
#include <functional>
#include <vector>

namespace capillary::test {

inline Scene sceneFrom(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
    return loadSceneFromString(yaml, "<test>", overrides);
}

// Runs substeps until `end` (s) at the scene's dt control; calls `each` after every one.
inline void runUntil(Simulation& sim, double end,
                     const std::function<void(const SubstepStats&)>& each = {}) {
    const double frame = 1.0 / sim.scene().time.fps;
    while (sim.time() < end - 1e-12) {
        const double nextFrame = (std::floor(sim.time() / frame + 1e-9) + 1) * frame;
        const TimeStep ts = sim.nextTimeStep(std::min(nextFrame, end) - sim.time());
        const SubstepStats s = sim.substep(ts);
        if (each) each(s);
    }
}

// The height y (m) of the highest φf crossing in the cell column (i, ·, k), the liquid
// below it; NaN when the column has none.
inline double surfaceHeightInColumn(const Simulation& sim, int i, int k) {
    const GridGeometry& g = sim.geometry();
    auto acc = sim.fluidSdf().getConstAccessor();
    for (int j = g.cells()[1] - 2; j >= 0; --j) {
        const double a = acc.getValue(openvdb::Coord(i, j, k));
        const double b = acc.getValue(openvdb::Coord(i, j + 1, k));
        if (a < 0 && b >= 0) return g.cellCenter(openvdb::Coord(i, j, k))[1] + g.dx() * a / (a - b);
    }
    return std::nan("");
}

// Mean surface height (m) over the cell columns with centres in [x0, x1], from the
// highest φf crossing of each column (the liquid below it).
inline double meanSurfaceHeight(const Simulation& sim, double x0, double x1) {
    const GridGeometry& g = sim.geometry();
    double sum = 0;
    int n = 0;
    for (int i = 0; i < g.cells()[0]; ++i) {
        const double x = g.cellCenter(openvdb::Coord(i, 0, 0))[0];
        if (x < x0 || x > x1) continue;
        for (int k = 0; k < g.cells()[2]; ++k) {
            const double h = surfaceHeightInColumn(sim, i, k);
            if (std::isfinite(h)) sum += h, ++n;
        }
    }
    return n ? sum / n : std::nan("");
}

inline openvdb::Vec3d particleCentroid(const Particles& p) {
    openvdb::Vec3d c(0.0);
    for (const auto& x : p.position) c += openvdb::Vec3d(x);
    return p.size() ? c / double(p.size()) : c;
}

}  // namespace capillary::test
