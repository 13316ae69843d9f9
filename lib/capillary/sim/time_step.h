// capillary/sim/time_step.h — how long the next substep may be.
//
//   TimeStep ts = chooseTimeStep(limits, timeToFrame);
//
// CFL: the largest dt with which a particle moving at u_max and accelerated by |g| moves
// at most cfl·dx:   u_max dt + ½|g| dt² = cfl·dx
//   → dt_cfl = (−u_max + sqrt(u_max² + 2|g| cfl dx)) / |g|      (cfl·dx/u_max when g = 0)
// Capillary (with surface tension σ > 0): the explicit σκ boundary value is stable only
// while dt resolves the fastest capillary wave the grid holds (Brackbill et al. 1992):
//   dt_cap = c √(ρ dx³ / (2πσ))        c = solver.capillary_cfl, default 1
// Brackbill's bound is c = 1 with the mean density of the two fluids; a free surface has
// no air mass, the mean is ρ/2, and the bound would be c = 1/√2 for an exact explicit
// scheme. With the fitted curvature a static drop (R = 8 voxels) keeps its volume within
// 0.5% and its kinetic energy decays at every c from 0.25 to 4, the spurious currents
// growing with c (docs/surface-tension.md §3). 1 is the default: half the substeps of
// 0.5 with spurious currents still small. (With central-difference curvature,
// fit_radius 0, c = 1 lets the volume wander; such scenes should set 0.25–0.5.)
// Frame: dt ≤ time to the next frame; when that is less than two steps the remainder is
// halved, so the frame does not end on a sliver of a step.
// max_substeps: dt ≥ frameLength / maxSubsteps; when this floor wins the CFL condition
// is violated, and the stats say so (limit "max_substeps").
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace capillary {

enum class StepLimit { Cfl, Capillary, Frame, MaxSubsteps };

inline const char* stepLimitName(StepLimit l) {
    switch (l) {
        case StepLimit::Cfl:
            return "cfl";
        case StepLimit::Capillary:
            return "capillary";
        case StepLimit::Frame:
            return "frame";
        case StepLimit::MaxSubsteps:
            return "max_substeps";
    }
    return "?";
}

struct TimeStep {
    double dt = 0;
    StepLimit limit = StepLimit::Cfl;
};

inline double cflTimeStep(double maxSpeed, double gravity, double dx, double cfl) {
    const double d = cfl * dx;
    if (gravity <= 0) return maxSpeed > 0 ? d / maxSpeed : std::numeric_limits<double>::infinity();
    return (-maxSpeed + std::sqrt(maxSpeed * maxSpeed + 2 * gravity * d)) / gravity;
}

inline double capillaryTimeStep(double density, double surfaceTension, double dx, double c) {
    if (surfaceTension <= 0) return std::numeric_limits<double>::infinity();
    return c * std::sqrt(density * dx * dx * dx / (2 * M_PI * surfaceTension));
}

// What limits a substep: the state (maxSpeed) and the scene (Simulation::nextTimeStep
// fills every field; the scene's defaults live in scene_schema.cpp only).
struct StepLimits {
    double maxSpeed = 0, gravity = 0, dx = 0, cfl = 0;
    double density = 0, surfaceTension = 0, capillaryCfl = 0;
    double frameLength = 0;
    int maxSubsteps = 1;
};

inline TimeStep chooseTimeStep(const StepLimits& l, double timeToFrame) {
    TimeStep ts{cflTimeStep(l.maxSpeed, l.gravity, l.dx, l.cfl), StepLimit::Cfl};
    const double cap = capillaryTimeStep(l.density, l.surfaceTension, l.dx, l.capillaryCfl);
    if (cap < ts.dt) ts = {cap, StepLimit::Capillary};
    const double floorDt = l.frameLength / l.maxSubsteps;
    if (ts.dt < floorDt) ts = {floorDt, StepLimit::MaxSubsteps};
    if (ts.dt >= timeToFrame)
        ts = {timeToFrame, StepLimit::Frame};
    else if (ts.dt > 0.5 * timeToFrame)
        ts = {0.5 * timeToFrame, StepLimit::Frame};
    return ts;
}

}  // namespace capillary
