// capillary/particles/advection.h — move particles through the divergence-free grid
// velocity, then keep them out of solids and inside the domain.
//
// Ralston's third-order Runge–Kutta in the (extrapolated) MAC velocity u:
//   k1 = u(x),  k2 = u(x + ½dt k1),  k3 = u(x + ¾dt k2),  x ← x + dt (2k1 + 3k2 + 4k3)/9
// A particle that ends inside a solid (φs < 0) is pushed out along ∇φs to
// φs = ε (ε = 0.05 dx), repeated up to four times for corners where colliders meet (a
// push out of one may end in the other). One that ends beyond a domain wall is reflected
// back across it, its velocity's normal part and APIC matrix with it: a wall stands for a
// plane of symmetry (grid/mac_velocity.h), beyond which the particle's image would enter
// as it leaves. (It is not clamped to ε inside: that would also move the particles seeded
// within ε of a wall and break an octant drop's symmetry with the whole drop,
// tests/physics/test_symmetry_planes.cpp.) Nothing is deleted here.
#pragma once

#include "capillary/geometry/solid_set.h"
#include "capillary/grid/mac_velocity.h"
#include "capillary/particles/particles.h"

namespace capillary {

// ε in voxels: how far outside the solids particles are kept (the push-out's target, and
// where reseeding may move a crowded cell's excess, particles/seeding.h).
constexpr double kSolidClearanceVoxels = 0.05;

// `walls`: how u continues past the domain walls (grid/mac_velocity.h).
void advectParticles(const GridGeometry& g, const MacVelocity& u, WallGhost walls,
                     const SolidSet& solids, double dt, Particles& particles);

}  // namespace capillary
