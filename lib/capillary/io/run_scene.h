// capillary/io/run_scene.h — the frame loop: substeps to each frame time, frames out.
//
//   RunTotals t = runScene(scene, {"out", /*quiet=*/false, petscOptions});
//
// Writes DIR/frame.NNNN.vdb (frame 0 is the initial state, then every output.every
// frames), DIR/stats.csv and DIR/run.json (rank 0 only). Progress (frame, substep, time,
// dt and its limit, particles, ETA) goes to stderr unless quiet.
#pragma once

#include "capillary/io/run_record.h"

#include <string>
#include <vector>

namespace capillary {

struct RunOptions {
    std::string outDir;
    bool quiet = false;
    std::vector<std::string> petscOptions;  // recorded in run.json
};

RunTotals runScene(const Scene& scene, const RunOptions& options);

}  // namespace capillary
