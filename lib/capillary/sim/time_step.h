// capillary/sim/time_step.h — how long the next substep may be.
//
//   TimeStep ts = chooseTimeStep(maxSpeed, |g|, dx, cfl, timeToFrame, frameLength, maxSubsteps);
//
// CFL: the largest dt with which a particle moving at u_max and accelerated by |g| moves
// at most cfl·dx:   u_max dt + ½|g| dt² = cfl·dx
//   → dt_cfl = (−u_max + sqrt(u_max² + 2|g| cfl dx)) / |g|      (cfl·dx/u_max when g = 0)
// Frame: dt ≤ time to the next frame; when that is less than two steps the remainder is
// halved, so the frame does not end on a sliver of a step.
// max_substeps: dt ≥ frameLength / maxSubsteps; when this floor wins the CFL condition
// is violated, and the stats say so (limit "max_substeps").
#pragma once

#include <algorithm>
#include <cmath>

namespace capillary {

enum class StepLimit { Cfl, Frame, MaxSubsteps };

inline const char* stepLimitName(StepLimit l) {
    return l == StepLimit::Cfl ? "cfl" : l == StepLimit::Frame ? "frame" : "max_substeps";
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

inline TimeStep chooseTimeStep(double maxSpeed, double gravity, double dx, double cfl,
                               double timeToFrame, double frameLength, int maxSubsteps) {
    TimeStep ts{cflTimeStep(maxSpeed, gravity, dx, cfl), StepLimit::Cfl};
    const double floorDt = frameLength / maxSubsteps;
    if (ts.dt < floorDt) ts = {floorDt, StepLimit::MaxSubsteps};
    if (ts.dt >= timeToFrame) ts = {timeToFrame, StepLimit::Frame};
    else if (ts.dt > 0.5 * timeToFrame) ts = {0.5 * timeToFrame, StepLimit::Frame};
    return ts;
}

}  // namespace capillary
