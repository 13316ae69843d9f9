// A closed axis-aligned box written as an OFF mesh (outward, counter-clockwise faces), for
// tests that need a moving collider: analytic box colliders are static, mesh colliders
// move by rigid keyframes (README, colliders).
#pragma once

#include <fmt/format.h>
#include <openvdb/openvdb.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace capillary::test {

// Writes the box [lo, hi] to <temp>/capillary-physics-tests/<name>; returns the path.
inline std::string writeBoxMeshFile(const std::string& name, const openvdb::Vec3d& lo,
                                    const openvdb::Vec3d& hi) {
    const auto dir = std::filesystem::temp_directory_path() / "capillary-physics-tests";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / name).string();
    std::ofstream f(path);
    f.precision(17);
    f << "OFF\n8 12 0\n";
    for (int k = 0; k < 8; ++k)  // corner k: bit 0 = x, bit 1 = y, bit 2 = z
        f << ((k & 1) ? hi[0] : lo[0]) << ' ' << ((k & 2) ? hi[1] : lo[1]) << ' '
          << ((k & 4) ? hi[2] : lo[2]) << '\n';
    const int faces[12][3] = {{0, 2, 3}, {0, 3, 1},   // z = lo (normal −z)
                              {4, 5, 7}, {4, 7, 6},   // z = hi
                              {0, 1, 5}, {0, 5, 4},   // y = lo
                              {2, 6, 7}, {2, 7, 3},   // y = hi
                              {0, 4, 6}, {0, 6, 2},   // x = lo
                              {1, 3, 7}, {1, 7, 5}};  // x = hi
    for (const auto& t : faces) f << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    return path;
}

}  // namespace capillary::test
