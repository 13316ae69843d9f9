// capillary/geometry/winding_number.h — the generalised winding number of a triangle
// mesh: the inside test that still has an answer where a closed mesh intersects itself.
//
//   WindingNumber w(mesh.points, mesh.triangles);
//   double n = w.at(x);   // 1 inside, 0 outside, 2 where two parts of the mesh overlap
//
// w(x) = Σ_t Ω_t(x) / 4π, Ω_t the signed solid angle triangle t subtends at x (Van
// Oosterom & Strackee 1983; Jacobson, Kavan & Sorkine-Hornung 2013). Faces are
// counter-clockwise seen from outside (TriangleMesh's convention), so w is +1 inside.
// A closed mesh gives integers off the surface; ray parity instead calls an overlap of two
// parts (w = 2) outside, which is why the mesh SDF's sign uses this where the mesh
// intersects itself (mesh_sdf.h).
//
// Evaluation is Barill, Dickson, Schmidt, Levin & Jacobson 2018 ("Fast winding numbers
// for soups and clouds"), to first order: a bounding-volume hierarchy over the triangles
// (median splits along the longest axis, at most 8 triangles a leaf); a node whose
// triangles all lie within radius r of their area-weighted centroid p̃ and with
// |x − p̃| > β·r contributes as a dipole, N·(p̃ − x) / (4π |p̃ − x|³), N = Σ area·normal;
// nearer nodes are opened, and leaves sum exact solid angles. The dipole's relative
// error is O((r/|x − p̃|)²): measured against the exact sum on icospheres, the largest
// error falls as β⁻³ — 0.048, 0.015, 0.0066 at β = 2, 3, 4
// (tests/geometry/test_winding_number.cpp) — so the default β = 2 stays 10× inside the ½
// that separates inside from outside, which is all the SDF's sign asks of it. Cost:
// O(log n) nodes per query.
#pragma once

#include <openvdb/openvdb.h>

#include <array>
#include <cstdint>
#include <vector>

namespace capillary {

class WindingNumber {
public:
    WindingNumber(const std::vector<openvdb::Vec3d>& points,
                  const std::vector<std::array<uint32_t, 3>>& triangles, double beta = 2.0);

    // The winding number at x; `skipTriangle` (an index into triangles, or −1) leaves one
    // triangle out — the value on that triangle's own surface, halfway between its sides.
    double at(const openvdb::Vec3d& x, int64_t skipTriangle = -1) const;

    // The exact sum over every triangle (the reference the hierarchy is tested against).
    double exactAt(const openvdb::Vec3d& x) const;

private:
    struct Node {
        openvdb::Vec3d centroid{0.0};    // area-weighted centroid of the node's triangles
        openvdb::Vec3d areaNormal{0.0};  // Σ area · unit normal
        double radius = 0;               // max distance from centroid to a corner
        uint32_t begin = 0, end = 0;     // range of order_
        int32_t left = -1, right = -1;   // children; -1 for a leaf
    };
    int32_t build(uint32_t begin, uint32_t end, const std::vector<openvdb::Vec3d>& centres);
    double solidAngle(uint32_t t, const openvdb::Vec3d& x) const;

    std::vector<openvdb::Vec3d> points_;
    std::vector<std::array<uint32_t, 3>> triangles_;
    std::vector<uint32_t> order_;  // triangle indices, grouped by leaf
    std::vector<uint32_t> rank_;   // position of each triangle in order_
    std::vector<Node> nodes_;      // nodes_[0] is the root
    double beta_;
};

}  // namespace capillary
