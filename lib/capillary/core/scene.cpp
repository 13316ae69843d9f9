// Loading a scene: parse the YAML, apply --set overrides (scene_overrides.cpp), walk the
// tree against the declared schema (scene_schema.cpp) filling in defaults
// (scene_resolve.cpp), then read the typed Scene (scene_read.cpp) and check what no single
// key can check alone (extents, overlaps, memory, index range; scene_checks.cpp).
#include "capillary/core/scene.h"

#include "capillary/core/error.h"
#include "capillary/core/scene_loader.h"
#include "capillary/core/scene_schema.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace capillary {
namespace {

using scene_loader::join;
using scene_loader::Loader;
using scene_loader::Loc;
using schema::Key;
using schema::Type;

// Writes the resolved tree: vec3s and empty lists in flow style, strings double-quoted
// (so that `dir: "yes"` stays a string for any YAML reader).
void emit(YAML::Emitter& out, const YAML::Node& node, const std::string& pattern) {
    const Key* key = schema::find(pattern);
    if (node.IsMap()) {
        out << YAML::BeginMap;
        for (const auto& kv : node) {
            out << YAML::Key << kv.first.Scalar() << YAML::Value;
            emit(out, kv.second,
                 key && key->type == Type::List ? pattern + "[]." + kv.first.Scalar()
                                                : join(pattern, kv.first.Scalar()));
        }
        out << YAML::EndMap;
    } else if (node.IsSequence()) {
        const bool flow = node.size() == 0 || (key && key->type == Type::Vec3);
        out << (flow ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
        for (const YAML::Node& element : node) emit(out, element, pattern);
        out << YAML::EndSeq;
    } else if (key && key->type == Type::String) {
        out << YAML::DoubleQuoted << node.Scalar();
    } else {
        out << node.Scalar();
    }
}

}  // namespace

Scene loadSceneFromString(const std::string& yaml, const std::string& sourceName,
                          const std::vector<std::string>& overrides) {
    Loader loader(sourceName);
    YAML::Node root = loader.parse(yaml);
    for (const std::string& o : overrides) loader.applyOverride(root, o);
    const YAML::Node resolved = loader.resolveMap(root, Loc{}, "");
    Scene scene = loader.read(resolved);
    loader.check(scene);
    YAML::Emitter out;
    emit(out, resolved, "");
    scene.resolvedYaml = std::string(out.c_str()) + "\n";
    return scene;
}

Scene loadScene(const std::string& path, const std::vector<std::string>& overrides) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw Error(path, "cannot read the scene file: it is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, fmt::format("cannot open the scene file: {}", std::strerror(errno)));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw Error(path, "cannot read the scene file");
    return loadSceneFromString(text.str(), path, overrides);
}

const std::string& defaultSceneYaml() {
    static const std::string yaml = R"(# capillary's built-in scene: a dam break around a sphere.
# A column of water in the left corner of a 16 x 8 x 8 cm tank collapses and runs into a
# half-buried ball on the floor. At dx = 2.5 mm the tank is 64 x 32 x 32 cells and the
# water about 100 k particles: about a minute on one core.
domain:
  min: [0, 0, 0]          # m
  max: [0.16, 0.08, 0.08] # m
  dx: 0.0025              # m, cell size
time:
  end: 0.5                # s
  fps: 24                 # frames per simulated second
gravity: [0, -9.81, 0]    # m/s^2
fluid:
  density: 1000           # kg/m^3, water
  bodies:
    - box: {min: [0, 0, 0], max: [0.05, 0.05, 0.08]}   # the water column, at rest
colliders:
  - sphere: {center: [0.11, 0.0, 0.04], radius: 0.02}  # a ball sitting half in the floor
solver:
  transfer: apic
  cfl: 1.0
output:
  dir: out
  every: 1
)";
    return yaml;
}

}  // namespace capillary
