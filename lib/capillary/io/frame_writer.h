// capillary/io/frame_writer.h — one VDB file per frame, written atomically.
//
//   writeFrame(dir, frame, sim);   // dir/frame.0007.vdb
//
// The file holds the FloatGrid level set `surface` (world units, negative inside the
// fluid), the FloatGrid `pressure` (Pa at the fluid cells of the last pressure solve, air
// at 0) and the points grid `particles` with a Vec3f attribute `v` (m/s). With the scene's
// `output.grids: diagnostic` also the FloatGrids `surface_wetted` (φf continued into the
// wetting solids by stage 4: what curvature, viscosity and pressure read; `surface` again
// when no collider has a contact angle), `curvature`
// (κ, 1/m, the cells within 2 voxels of the surface; the surface-tension boundary value is
// σκ) and, where colliders have a contact angle and ghost_offset > 0,
// `curvature_across_walls` (κ⊥, 1/m, the ghosts' shear correction, levelset/fluid_sdf.h),
// and the Vec3SGrid `velocity` (m/s at the band's cell centres, each component the mean
// of the cell's two MAC faces: the substep's divergence-free, extrapolated velocity),
// each as the frame's last substep left it. It is written to a temporary name and
// renamed, so a reader never sees half a frame.
#pragma once

#include <string>

namespace capillary {

class Simulation;

std::string frameFileName(int frame);  // "frame.0007.vdb"
void writeFrame(const std::string& dir, int frame, const Simulation& sim);

}  // namespace capillary
