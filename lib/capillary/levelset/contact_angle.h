// capillary/levelset/contact_angle.h — DESIGN stage 4: the fluid SDF continued into the
// solids so that the curvature and the pressure see the wall's contact angle.
//
//   openvdb::FloatGrid::Ptr wet = extrapolateContactAngle(geometry, phiF, solids, band, p);
//
// Without this stage the liquid's SDF ends at the solid surface as if the solid were
// air: the curvature at the contact line pulls the liquid off the wall (the talk's
// hydrophobic Fig. 2a, an apparent angle near 180°). The talk's Algorithm 1 (§3) writes,
// in every solid voxel (φs ≤ 0) whose fluid distance is below depth·dx,
//
//   if −φs > φf:  φf ← −φs
//   d  ← √(φf² − φs²)                        (distance along the wall to the contact line)
//   φf ← sin θ · d + cos θ · φs
//
// with φf > 0 outside the liquid and θ through the liquid (0° wets, 90° neutral, 180°
// repels). The new
// zero set continues the liquid–air interface into the solid as a plane at angle θ to
// the wall through the contact line: beside a contact line, at tangential distance a on
// the dry side and depth h, the particle SDF reads √(a² + h²), so d = a and
// φf = a sin θ − h cos θ, the signed distance to that plane. Beneath the liquid d = 0 and
// φf = cos θ · φs < 0: the solid under a drop reads as liquid (so partly solid cells there
// take part in the pressure solve as liquid, not as air at p = 0).
//
// Then the extended φf is redistanced (fast sweeping, as stage 3) and smoothed by
// `smoothingIterations` Gaussian passes (OpenVDB tools::Filter::gaussian, 3³) in the
// solid voxels within smoothingBand voxels of its surface, as the talk does ("near the
// solid surface"): the continuation meets the wall unevenly and its kinks would show in
// the curvature. Only the solid voxels (φs ≤ 0) take the result: the liquid's own
// surface, outside the solid, is left as stage 3 built it (contact_angle.cpp says why).
// The default is no pass: a pass rounds the continuation's corner at the contact line,
// which reads as a less wetting wall (a 60° sessile drop's apparent angle rises by
// degrees; tests/physics/test_sessile_drop.cpp, docs/validation.md).
//
// One change to the talk's algorithm: the tangential distance d is read at the wall.
// The talk takes d = √(φf² − φs²) from the voxel's own φf, which is a only where the
// particle surface ends exactly at the wall, and beneath the liquid clamps it to 0 (line
// 3), writing cos θ · φs — at θ = 90° exactly 0, the surface itself, where the continued
// plane should read a sin θ + cos θ φs with a < 0. Our particle surface reaches ~½–1
// voxel into the wall (spheres of one voxel radius), so d comes out short on the dry side
// too. The talk's form is not used because on a θ = 90° hemisphere (10 voxels per
// radius) it pulls the continuation ½ voxel into the liquid, the contact-line curvature
// goes negative, and the drop spreads and diverges within milliseconds
// (docs/method-notes.md, "Algorithm 1 with the tangential distance read at the wall").
// Here a is read from φf at the
// wall point above the voxel, x − φs n, by one Newton step along the wall:
// a = φf(wall) / |∇t φf(wall)|, the tangential slope |∇t φf| clamped to [sin θ, 1].
// On the dry side of a surface that ends at the wall φf(wall) = a and the slope is 1;
// where the surface is continued into the solid — beneath the liquid, where it meets the
// wall at θ, and on the dry side too once the ghost particles (fluid_sdf.h) have carried
// it through the wall at θ — φf(wall) = a sin θ and the slope is sin θ. Either way the
// result is a sin θ + cos θ φs, the distance to the plane at θ through the contact line,
// continuous there and straight down at 90°. (Reading a = φf(wall) on the dry side, as
// the talk's geometry suggests, would count sin θ twice behind a ghost-continued surface:
// the continuation would run at atan(sin²θ / cos θ) — 35° for 45°, 16° for 30° — and a
// meniscus in a slot settle far too wetting, the capillary rise too high.) Beneath a
// drop the slope is ~0 and the clamp makes the term φf(wall), negative: liquid.
//
// Past 90°: the talk stops at 90° because its d is an unsigned distance (DESIGN.md).
// Read at the wall, the tangential term is signed, and the same formula is the plane at
// θ for θ ∈ (90°, 180°] too — it then runs beneath the liquid, and the solid under the
// contact line reads air (hydrophobic). Stable on the 120° sessile drop
// (tests/physics/test_sessile_drop.cpp asserts its mean angle within 5° of 120°).
//
// Simplification, the talk's: the continuation is a plane — it ignores the wall's own
// curvature within the depth.
// Colliders without a contact angle are left as they are.
#pragma once

#include "capillary/geometry/solid_set.h"
#include "capillary/grid/grid_geometry.h"

#include <openvdb/openvdb.h>

#include <algorithm>
#include <cmath>

namespace capillary {

struct ContactAngleParams {
    double depthVoxels = 4;          // Algorithm 1 where φf < depth·dx (the talk: 4)
    int smoothingIterations = 0;     // Gaussian passes near the solid (the talk: 1)
    double smoothingBandVoxels = 2;  // ... within this many voxels of its surface
};

// The continued φf at one solid voxel (Algorithm 1 with the tangential distance read at
// the wall, see the header): φs (m, ≤ 0 in the solid), θ (radians, 0 … π), φf at the
// wall point above the voxel (m) and the magnitude of its gradient along the wall there
// (dimensionless). The caller checks φs ≤ 0 and that the voxel's own φf is below
// depth·dx.
inline double contactAngleExtrapolation(double phiS, double theta, double phiFAtWall,
                                        double slopeAlongWall) {
    const double s = std::sin(theta);
    const double slope = std::max(std::min(slopeAlongWall, 1.0), s);  // |∇t φf| ∈ [sin θ, 1]
    const double tangential = slope > 0 ? phiFAtWall * s / slope : 0.0;  // a sin θ
    return tangential + std::cos(theta) * phiS;
}

// Stage 4 over the band: φf extended into the solids that have a contact angle,
// redistanced and smoothed near them. Returns a new level set (same transform, a band
// covering φf's and the band's solid voxels); φf itself is not changed. The sweeps run
// on φf within ⌈depth⌉ + 2 voxels of the band's voxels within smoothingBand of a solid
// (any solid, with a contact angle or not), and the solid voxels' values are clamped to
// ±(⌈depth⌉ + 2)·dx.
openvdb::FloatGrid::Ptr extrapolateContactAngle(const GridGeometry& g,
                                                const openvdb::FloatGrid& phiF,
                                                const SolidSet& solids,
                                                const openvdb::MaskGrid& band,
                                                const ContactAngleParams& params);

}  // namespace capillary
