// capillary/core/stage_timer.h — wall-clock seconds per named stage of a substep.
//
//   StageTimes times;
//   { ScopedStage s(times, Stage::Pressure); ... }   // adds the elapsed seconds
//   times[Stage::Pressure]
#pragma once

#include <array>
#include <chrono>

namespace capillary {

// The stages of DESIGN.md in substep order.
enum class Stage {
    ColliderUpdate,
    AdvectParticles,
    FluidSdf,
    ContactAngle,
    Curvature,
    ParticlesToGrid,
    Viscosity,
    Pressure,
    ExtrapolateVelocity,
    GridToParticles,
    Count
};

inline const char* stageName(Stage s) {
    static const char* names[] = {"collider_update",  "advect_particles", "fluid_sdf",
                                  "contact_angle",    "curvature",        "particles_to_grid",
                                  "viscosity",        "pressure",         "extrapolate_velocity",
                                  "grid_to_particles"};
    return names[int(s)];
}

struct StageTimes {
    std::array<double, size_t(Stage::Count)> seconds{};
    double& operator[](Stage s) { return seconds[size_t(s)]; }
    double operator[](Stage s) const { return seconds[size_t(s)]; }
    StageTimes& operator+=(const StageTimes& o) {
        for (size_t i = 0; i < seconds.size(); ++i) seconds[i] += o.seconds[i];
        return *this;
    }
};

class ScopedStage {
public:
    ScopedStage(StageTimes& t, Stage s) : t_(t), s_(s), start_(std::chrono::steady_clock::now()) {}
    ~ScopedStage() {
        t_[s_] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    StageTimes& t_;
    Stage s_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace capillary
