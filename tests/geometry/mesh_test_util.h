// Helpers of the geometry tests: temporary mesh files, an icosphere, the real meshes'
// directory, and an independent inside test (ray parity) to check signs against.
#pragma once

#include "capillary/core/error.h"

#include <gtest/gtest.h>
#include <openvdb/openvdb.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace meshtest {

using openvdb::Vec3d;
using Tri = std::array<uint32_t, 3>;

inline std::string meshPath(const std::string& name) {
    const std::string p = std::string(CAPILLARY_MESH_DIR) + "/" + name;
    if (!std::filesystem::exists(p))
        ADD_FAILURE() << p
                      << " is missing: run scripts/setup.sh (it extracts libcgal-demo's meshes)";
    return p;
}

// A fresh path in the temp directory (removed by the caller or left for inspection).
inline std::string tempPath(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "capillary-geometry-tests";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

inline std::string writeText(const std::string& name, const std::string& text) {
    const std::string p = tempPath(name);
    std::ofstream(p) << text;
    return p;
}

inline std::string writeOff(const std::string& name, const std::vector<Vec3d>& v,
                            const std::vector<Tri>& f) {
    const std::string p = tempPath(name);
    std::ofstream o(p);
    o.precision(17);
    o << "OFF\n" << v.size() << " " << f.size() << " 0\n";
    for (const auto& x : v) o << x[0] << " " << x[1] << " " << x[2] << "\n";
    for (const auto& t : f) o << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    return p;
}

// Wavefront OBJ (1-based corner indices).
inline std::string writeObj(const std::string& name, const std::vector<Vec3d>& v,
                            const std::vector<Tri>& f) {
    const std::string p = tempPath(name);
    std::ofstream o(p);
    o.precision(17);
    for (const auto& x : v) o << "v " << x[0] << " " << x[1] << " " << x[2] << "\n";
    for (const auto& t : f) o << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
    return p;
}

// The file name of frame `frame` of a printf pattern with one integer field.
inline std::string frameName(const std::string& pattern, int frame) {
    char buf[512];
    std::snprintf(buf, sizeof buf, pattern.c_str(), frame);
    return buf;
}

// Writes frames[i] as frame first + i of `pattern` (a name in the temp directory, e.g.
// "ball.%04d.off"; the extension picks OFF or OBJ) with the faces f; returns the full
// pattern path.
inline std::string writeSequence(const std::string& pattern, int first,
                                 const std::vector<std::vector<Vec3d>>& frames,
                                 const std::vector<Tri>& f) {
    const bool obj = pattern.size() > 4 && pattern.substr(pattern.size() - 4) == ".obj";
    for (size_t i = 0; i < frames.size(); ++i) {
        const std::string name = frameName(pattern, first + int(i));
        obj ? writeObj(name, frames[i], f) : writeOff(name, frames[i], f);
    }
    return tempPath(pattern);
}

// The box [lo, hi] as 12 triangles; vertex i has x = hi by bit 0, y = hi by bit 1,
// z = hi by bit 2 (the loader fixes the winding if needed).
inline void boxMesh(const Vec3d& lo, const Vec3d& hi, std::vector<Vec3d>& v, std::vector<Tri>& f) {
    v.clear();
    for (int i = 0; i < 8; ++i)
        v.emplace_back((i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]);
    f = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
         {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
}

// Icosahedron subdivided `levels` times (20·4^levels faces), vertices on the sphere of
// radius r about c, faces counter-clockwise seen from outside.
inline void icosphere(int levels, double r, const Vec3d& c, std::vector<Vec3d>& v,
                      std::vector<Tri>& f) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    for (auto& x : v) x.normalize();
    f = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
         {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
         {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
        auto m = [&](uint32_t a, uint32_t b) {
            const auto key = std::make_pair(std::min(a, b), std::max(a, b));
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            v.push_back((v[a] + v[b]).unitSafe());
            return mid[key] = uint32_t(v.size() - 1);
        };
        std::vector<Tri> g;
        for (const auto& q : f) {
            const uint32_t a = m(q[0], q[1]), b = m(q[1], q[2]), d = m(q[2], q[0]);
            g.push_back({q[0], a, d});
            g.push_back({q[1], b, a});
            g.push_back({q[2], d, b});
            g.push_back({a, b, d});
        }
        f = g;
    }
    for (auto& x : v) x = c + r * x;
}

// Reference inside test: parity of the crossings of the ray x + s·dir, s > 0, with the
// triangles (Möller–Trumbore). Valid for a closed surface, and for an open one when the
// ray cannot pass through its hole.
inline bool insideByParity(const Vec3d& x, const Vec3d& dir, const std::vector<Vec3d>& v,
                           const std::vector<Tri>& f) {
    int crossings = 0;
    for (const auto& t : f) {
        const Vec3d e1 = v[t[1]] - v[t[0]], e2 = v[t[2]] - v[t[0]];
        const Vec3d p = dir.cross(e2);
        const double det = e1.dot(p);
        if (std::abs(det) < 1e-300) continue;
        const Vec3d s = x - v[t[0]];
        const double u = s.dot(p) / det;
        if (u < 0 || u > 1) continue;
        const Vec3d q = s.cross(e1);
        const double w = dir.dot(q) / det;
        if (w < 0 || u + w > 1) continue;
        if (e2.dot(q) / det > 0) ++crossings;
    }
    return crossings % 2 == 1;
}

// The message of the capillary::Error `f` throws ("" and a test failure if it does not).
template <class F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const capillary::Error& e) {
        std::printf("  message: %s\n", e.what());
        return e.what();
    }
    ADD_FAILURE() << "no capillary::Error thrown";
    return "";
}

}  // namespace meshtest
