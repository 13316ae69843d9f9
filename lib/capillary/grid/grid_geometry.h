// capillary/grid/grid_geometry.h — where the simulation grid sits in the world.
//
//   GridGeometry g(scene.domain.min, scene.domain.max, scene.domain.dx);
//   openvdb::Vec3d x = g.cellCenter({i, j, k});   // world position of cell (i,j,k)
//   openvdb::Vec3d s = g.worldToIndex(x);         // continuous index, centres at integers
//
// Cell (i,j,k), 0 <= i < cells[0] etc., is the cube [min + ijk·dx, min + (ijk+1)·dx].
// The OpenVDB transform maps index space to world space with voxel centres at integer
// index coordinates, so cell (i,j,k) is voxel (i,j,k) of every grid.
//
// MAC staggering (OpenVDB's own convention for staggered grids): component a of the
// velocity stored at voxel (i,j,k) lives on the face between cells ijk − e_a and ijk,
// i.e. at index position ijk − ½e_a. Faces on the domain boundary (i = 0 or
// i = cells[0] for the x component) are walls.
#pragma once

#include <openvdb/openvdb.h>

#include <algorithm>
#include <array>

namespace capillary {

class GridGeometry {
public:
    GridGeometry() = default;
    GridGeometry(const std::array<double, 3>& min, const std::array<double, 3>& max, double dx);

    double dx() const { return dx_; }
    const openvdb::Vec3d& min() const { return min_; }
    const openvdb::Coord& cells() const { return cells_; }  // cell counts per axis
    openvdb::math::Transform::Ptr transform() const { return transform_; }

    openvdb::Vec3d cellCenter(const openvdb::Coord& c) const {
        return min_ + dx_ * (openvdb::Vec3d(c.asVec3d()) + openvdb::Vec3d(0.5));
    }
    // World position of the face storing component `axis` at voxel c.
    openvdb::Vec3d faceCenter(const openvdb::Coord& c, int axis) const {
        openvdb::Vec3d p = cellCenter(c);
        p[axis] -= 0.5 * dx_;
        return p;
    }
    openvdb::Vec3d worldToIndex(const openvdb::Vec3d& x) const {
        return (x - min_) / dx_ - openvdb::Vec3d(0.5);
    }
    openvdb::Vec3d indexToWorld(const openvdb::Vec3d& s) const {
        return min_ + dx_ * (s + openvdb::Vec3d(0.5));
    }
    // The cell containing world point x (may lie outside the domain).
    openvdb::Coord cellOf(const openvdb::Vec3d& x) const {
        const openvdb::Vec3d s = (x - min_) / dx_;
        return openvdb::Coord(int(std::floor(s[0])), int(std::floor(s[1])), int(std::floor(s[2])));
    }
    bool insideDomain(const openvdb::Coord& c) const {
        return c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[0] < cells_[0] && c[1] < cells_[1] &&
               c[2] < cells_[2];
    }
    // Is the face storing component `axis` at voxel c a domain wall (or outside)?
    bool isWallFace(const openvdb::Coord& c, int axis) const {
        for (int a = 0; a < 3; ++a) {
            const int hi = cells_[a] + (a == axis ? 1 : 0);
            if (c[a] < 0 || c[a] >= hi) return true;
        }
        return c[axis] == 0 || c[axis] == cells_[axis];
    }
    // Is it a wall face normal to `axis` (c[axis] = 0 or n, inside along the other axes)?
    bool isWallNormalFace(const openvdb::Coord& c, int axis) const {
        if (c[axis] != 0 && c[axis] != cells_[axis]) return false;
        for (int a = 0; a < 3; ++a)
            if (a != axis && (c[a] < 0 || c[a] >= cells_[a])) return false;
        return true;
    }
    // The cell inside the domain whose mirror image across the walls cell c is (index
    // −1 → 0, n → n − 1 along each axis c lies beyond; exact for c up to n cells out):
    // the walls as planes of symmetry.
    openvdb::Coord mirrorInside(openvdb::Coord c) const {
        for (int a = 0; a < 3; ++a)
            c[a] = c[a] < 0 ? -1 - c[a] : (c[a] >= cells_[a] ? 2 * cells_[a] - 1 - c[a] : c[a]);
        return c;
    }
    // Distance from world point x to the nearest domain wall (< 0 outside the domain),
    // or to the nearer of the two walls across `axis` only.
    double wallDistance(const openvdb::Vec3d& x, int axis) const {
        return std::min(x[axis] - min_[axis], min_[axis] + cells_[axis] * dx_ - x[axis]);
    }
    double wallDistance(const openvdb::Vec3d& x) const {
        return std::min({wallDistance(x, 0), wallDistance(x, 1), wallDistance(x, 2)});
    }
    // Row-major key of a cell, unique over the domain (used to sort particles by cell).
    int64_t cellKey(const openvdb::Coord& c) const {
        return (int64_t(c[0]) * cells_[1] + c[1]) * int64_t(cells_[2]) + c[2];
    }

private:
    openvdb::Vec3d min_{0.0};
    double dx_ = 1;
    openvdb::Coord cells_{0, 0, 0};
    openvdb::math::Transform::Ptr transform_;
};

}  // namespace capillary
