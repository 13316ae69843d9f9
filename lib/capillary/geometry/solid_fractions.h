// capillary/geometry/solid_fractions.h — open area fractions of MAC faces (Batty,
// Bertails & Bridson 2007): the weights of the variational pressure projection.
//
//   w_f = 1 − (area of face f inside the solids) / dx²
//
// The solid area is computed from φs sampled at the face corners:
// the face is split into four triangles about its centre (centre value = mean of the
// four corners) and each triangle's inside fraction is exact for φs linear on it.
// Domain walls have w = 0.
//
// A corner with φs ≤ 0 counts as inside, and |φs| below solidSurfaceTolerance(dx) is
// snapped to 0 first: a face lying in a solid's surface (an analytic box whose side is
// on a grid plane) is then closed, whatever sign the roundoff of the corner positions
// gives φs there (without the snap a roundoff of ±1e-18 m can leave the faces on a
// tray's side walls open on some rows, and the cells inside the walls — air to the free
// surface — drain the puddle). A face that only
// touches a solid along an edge or at a corner still has zero solid area.
#pragma once

#include "capillary/geometry/solid_set.h"
#include "capillary/grid/grid_geometry.h"

#include <openvdb/openvdb.h>

#include <array>

namespace capillary {

// |φs| below this (m) is treated as exactly on the solid surface (see above).
inline double solidSurfaceTolerance(double dx) { return 1e-6 * dx; }

// Fraction of a triangle where a function linear on it, with vertex values a, b, c, is
// ≤ 0 (a triangle lying in the zero set counts as inside; one touching it along an edge
// or at a vertex has zero inside area either way).
inline double triangleFractionInside(double a, double b, double c) {
    const int n = (a <= 0) + (b <= 0) + (c <= 0);
    if (n == 0) return 0;
    if (n == 3) return 1;
    // Rotate so that `a` is the odd one out (the only inside vertex, or the only outside
    // one); the denominators below are then strictly nonzero.
    const bool oddInside = n == 1;
    if ((b <= 0) == oddInside)
        std::swap(a, b);
    else if ((c <= 0) == oddInside)
        std::swap(a, c);
    const double f = a * a / ((a - b) * (a - c));
    return oddInside ? f : 1 - f;
}

// Fraction of a square face where φ ≤ 0, from its corner values in cyclic order.
inline double squareFractionInside(double p0, double p1, double p2, double p3) {
    const double m = 0.25 * (p0 + p1 + p2 + p3);
    return 0.25 * (triangleFractionInside(p0, p1, m) + triangleFractionInside(p1, p2, m) +
                   triangleFractionInside(p2, p3, m) + triangleFractionInside(p3, p0, m));
}

// Open fraction of the face storing component `axis` at voxel c.
double faceOpenFraction(const GridGeometry& g, const SolidSet& solids, const openvdb::Coord& c,
                        int axis);

// Face weights for the three components over the active topology of `mask`
// (every voxel of mask gets its three faces' weights).
std::array<openvdb::FloatGrid::Ptr, 3> computeFaceWeights(const GridGeometry& g,
                                                          const SolidSet& solids,
                                                          const openvdb::MaskGrid& mask);

}  // namespace capillary
