// Helpers shared by the physics tests: scenes from YAML text, running to a time.
#pragma once

#include "capillary/core/scene.h"
#include "capillary/sim/simulation.h"

#include <functional>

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

inline openvdb::Vec3d particleCentroid(const Particles& p) {
    openvdb::Vec3d c(0.0);
    for (const auto& x : p.position) c += openvdb::Vec3d(x);
    return p.size() ? c / double(p.size()) : c;
}

}  // namespace capillary::test
