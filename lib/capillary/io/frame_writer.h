// capillary/io/frame_writer.h — one VDB file per frame, written atomically.
//
//   writeFrame(dir, frame, sim);   // dir/frame.0007.vdb
//
// The file holds the FloatGrid level set `surface` (world units, negative inside the
// fluid), the FloatGrid `pressure` (Pa at the fluid cells of the last pressure solve, air
// at 0) and the points grid `particles` with a Vec3f attribute `v` (m/s). It is written
// to a temporary name and renamed, so a reader never sees half a frame.
#pragma once

#include <string>

namespace capillary {

class Simulation;

std::string frameFileName(int frame);  // "frame.0007.vdb"
void writeFrame(const std::string& dir, int frame, const Simulation& sim);

}  // namespace capillary
