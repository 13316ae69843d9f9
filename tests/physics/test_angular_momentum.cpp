// APIC keeps the angular momentum of a rigidly spinning ball in free flight; PIC loses it.
//
// Reference: L = Σ m (x − x̄) × v is conserved (no torque acts on a free ball). APIC
// (Jiang et al. 2015) conserves it exactly in the transfers: within 1% over 100
// substeps. PIC averages the rotation away: the test shows it loses more than 10%.
#include "physics_util.h"

#include <gtest/gtest.h>

using namespace capillary;

namespace {
const char* kSpinningBall = R"(
domain: {min: [0, 0, 0], max: [0.024, 0.024, 0.024], dx: 0.001}
time: {fps: 24}
gravity: [0, 0, 0]
fluid:
  bodies:
    - sphere: {center: [0.012, 0.012, 0.012], radius: 0.006, angular_velocity: [0, 0, 20]}
)";

double angularMomentumZ(const Particles& p) {
    const openvdb::Vec3d c = test::particleCentroid(p);
    double L = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        const openvdb::Vec3d r = openvdb::Vec3d(p.position[i]) - c;
        const openvdb::Vec3d v(p.velocity[i]);
        L += r[0] * v[1] - r[1] * v[0];
    }
    return L;  // per unit particle mass
}

double lossAfter100Substeps(const std::string& transfer) {
    Simulation sim(
        test::sceneFrom(kSpinningBall, {"solver.transfer=" + transfer, "solver.flip_ratio=0"}));
    const double L0 = angularMomentumZ(sim.particles());
    const size_t n0 = sim.particles().size();
    for (int i = 0; i < 100; ++i) sim.substep({/*dt=*/2e-4, StepLimit::Cfl});
    // Compare per particle: reseeding may change the count slightly.
    const double L1 = angularMomentumZ(sim.particles()) * double(n0) / sim.particles().size();
    return 1 - L1 / L0;
}
}  // namespace

TEST(AngularMomentum, ApicKeepsItPicLosesIt) {
    const double apicLoss = lossAfter100Substeps("apic");
    const double picLoss = lossAfter100Substeps("flip");  // flip_ratio 0 = PIC
    std::printf("angular momentum lost over 100 substeps: APIC %.3f%%, PIC %.1f%%\n",
                100 * apicLoss, 100 * picLoss);
    EXPECT_LT(std::abs(apicLoss), 0.01);
    EXPECT_GT(picLoss, 0.10);
}
