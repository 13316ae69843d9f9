// capillary/particles/particles.h — FLIP/APIC particles, stored as arrays.
//
//   Particles p;
//   p.add(x, v);                      // position (m), velocity (m/s), zero affine matrix
//   p.position[i], p.velocity[i], p.affine[i]
//
// `affine` is APIC's C_p (Jiang et al. 2015): the particle's local velocity gradient,
// row a = ∇u_a, so that u_a(x) ≈ v_a + C_p[a]·(x − x_p) near the particle.
#pragma once

#include <openvdb/openvdb.h>

#include <vector>

namespace capillary {

struct Particles {
    std::vector<openvdb::Vec3f> position;
    std::vector<openvdb::Vec3f> velocity;
    std::vector<openvdb::Mat3s> affine;

    size_t size() const { return position.size(); }
    void add(const openvdb::Vec3f& x, const openvdb::Vec3f& v,
             const openvdb::Mat3s& c = openvdb::Mat3s::zero()) {
        position.push_back(x);
        velocity.push_back(v);
        affine.push_back(c);
    }
    void reserve(size_t n) {
        position.reserve(n);
        velocity.reserve(n);
        affine.reserve(n);
    }
    // Keeps the particles whose `keep[i]` is true, in order.
    void compact(const std::vector<char>& keep);
    // Reorders so that new index i holds old index order[i].
    void permute(const std::vector<size_t>& order);
};

}  // namespace capillary
