// Loading a scene: parse the YAML, apply --set overrides, walk the tree against the
// declared schema (scene_schema.cpp) filling in defaults, then read the typed Scene and
// check what no single key can check alone (extents, overlaps, memory, index range).
#include "capillary/core/scene.h"

#include "capillary/core/error.h"
#include "capillary/core/scene_schema.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

namespace capillary {
namespace {

using schema::Key;
using schema::Type;

constexpr double kPi = 3.14159265358979323846;

struct Override {
    std::string text;               // "solver.cfl=0.5" as given
    YAML::Node value;               // the parsed value, as inserted into the tree
    std::vector<YAML::Node> nodes;  // the value and the maps and lists created to hold it
};

// Where a value sits, for messages.
struct Loc {
    std::string path;                    // "fluid.bodies[1].sphere.radius"
    int line = 1;                        // 1-based line of the value
    int keyLine = 1;                     // 1-based line of the key naming it
    const Override* override = nullptr;  // set when the value came from --set
    bool isDefault = false;              // filled in from the schema
};

int lineOf(const YAML::Node& node, int fallback) {
    if (!node.IsDefined() || node.Mark().is_null()) return fallback;
    return node.Mark().line + 1;
}

std::string join(const std::string& parent, const std::string& name) {
    return parent.empty() ? name : parent + "." + name;
}

bool isIndex(const std::string& s) {
    return !s.empty() && s.size() < 10 &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

std::string unknownKey(const std::string& pattern, const std::string& parentPath,
                       const std::string& name) {
    std::vector<std::string> siblings;
    for (const Key* k : schema::children(pattern)) siblings.push_back(k->name());
    const std::string path = join(parentPath, name);
    const Key* parent = schema::find(pattern);
    if (parent && parent->type != Type::Map)
        return fmt::format("unknown key '{}': '{}' is {} and has no keys{}", path, parentPath,
                           schema::typeName(parent->type),
                           parent->type == Type::Vec3   ? " (index it with 0, 1 or 2)"
                           : parent->type == Type::List ? " (index its elements: 0, 1, ...)"
                                                        : "");
    const std::string guess = schema::closest(name, siblings);
    if (!guess.empty())
        return fmt::format("unknown key '{}' (did you mean '{}'?)", path, join(parentPath, guess));
    for (const Key& k : schema::keys())
        if (k.name() == name)
            return fmt::format("unknown key '{}' ('{}' is a key of '{}')", path, name,
                               k.path.substr(0, k.path.size() - name.size() - 1));
    return fmt::format("unknown key '{}'; expected one of: {}", path, fmt::join(siblings, ", "));
}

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

class Loader {
public:
    explicit Loader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const Loc& at, const std::string& what, bool withPath = true) const {
        std::string where = at.override ? fmt::format("{}: --set {}", source_, at.override->text)
                                        : fmt::format("{}:{}", source_, at.line);
        if (withPath && !at.path.empty()) where += ": " + at.path;
        throw Error(where, what);
    }

    YAML::Node parse(const std::string& yaml) const {
        std::vector<YAML::Node> docs;
        try {
            docs = YAML::LoadAll(yaml);
        } catch (const YAML::Exception& e) {
            // yaml-cpp reports an unclosed bracket at the end of the text: clamp to the last line.
            const int lines = int(std::count(yaml.begin(), yaml.end(), '\n')) +
                              (!yaml.empty() && yaml.back() != '\n');
            throw Error(
                fmt::format("{}:{}", source_, std::clamp(e.mark.line + 1, 1, std::max(1, lines))),
                "YAML syntax error: " + e.msg);
        }
        if (docs.size() > 1)
            fail(Loc{"", lineOf(docs[1], 1)},
                 fmt::format("expected one YAML document, found {}", docs.size()));
        if (docs.empty() || docs[0].IsNull()) return YAML::Node(YAML::NodeType::Map);
        if (!docs[0].IsMap())
            fail(Loc{"", lineOf(docs[0], 1)},
                 "expected a map of scene keys at the top level, found " +
                     schema::describe(docs[0]));
        return docs[0];
    }

    void applyOverride(YAML::Node root, const std::string& text);
    YAML::Node resolveMap(const YAML::Node& in, const Loc& at, const std::string& pattern);
    Scene read(const YAML::Node& resolved) const;
    void check(Scene& scene) const;

private:
    YAML::Node resolveValue(const Key& key, const YAML::Node& in, const Loc& at);
    YAML::Node resolveList(const Key& key, const YAML::Node& in, const Loc& at);
    void checkMeshSource(Collider& c) const;
    Loc child(const Loc& parent, const std::string& segment, const YAML::Node& keyNode,
              const YAML::Node& value) const;
    const Loc& loc(const std::string& path) const { return locs_.at(path); }

    std::string source_;
    std::vector<std::unique_ptr<Override>> overrides_;
    std::map<std::string, Loc> locs_;  // every concrete path of the resolved scene
};

Loc Loader::child(const Loc& parent, const std::string& segment, const YAML::Node& keyNode,
                  const YAML::Node& value) const {
    Loc c;
    c.path = segment[0] == '[' ? parent.path + segment : join(parent.path, segment);
    c.keyLine = lineOf(keyNode, parent.line);
    c.line = value.IsDefined() && value.IsNull() ? c.keyLine : lineOf(value, c.keyLine);
    c.override = parent.override;
    for (const auto& ov : overrides_)
        for (const YAML::Node& n : ov->nodes)
            if (value.IsDefined() && value.is(n)) c.override = ov.get();
    return c;
}

// "key.path=value": checked against the schema, then set in the tree (creating maps and
// appending list elements as needed; a numeric segment indexes a list or a vec3).
void Loader::applyOverride(YAML::Node root, const std::string& text) {
    overrides_.push_back(std::make_unique<Override>(Override{text, {}, {}}));
    Override& ov = *overrides_.back();
    Loc at;
    at.override = &ov;
    const size_t eq = text.find('=');
    if (eq == std::string::npos) fail(at, "malformed override: expected key.path=value");
    std::string keyPath = text.substr(0, eq);
    keyPath.erase(keyPath.find_last_not_of(" \t") + 1);
    keyPath.erase(0, keyPath.find_first_not_of(" \t"));
    std::vector<std::string> segments;
    std::stringstream ss(keyPath);
    for (std::string s; std::getline(ss, s, '.');) segments.push_back(s);
    if (segments.empty() || keyPath.back() == '.' ||
        std::any_of(segments.begin(), segments.end(), [](auto& s) { return s.empty(); }))
        fail(at, "malformed override: empty segment in the key path");

    std::string pattern, concrete;
    const Key* key = nullptr;
    for (size_t i = 0; i < segments.size(); ++i) {
        const std::string& seg = segments[i];
        if (key && key->type == Type::List && isIndex(seg)) {
            pattern += "[]", concrete += "[" + seg + "]";
            continue;
        }
        if (key && key->type == Type::Vec3 && isIndex(seg) && std::stoi(seg) < 3 &&
            i + 1 == segments.size()) {
            concrete += "[" + seg + "]";
            continue;
        }
        key = schema::find(join(pattern, seg));
        if (!key) fail(at, unknownKey(pattern, concrete, seg), /*withPath=*/false);
        pattern = key->path, concrete = join(concrete, seg);
    }
    try {
        ov.value = YAML::Load(text.substr(eq + 1));
    } catch (const YAML::Exception& e) {
        fail(at, "the value is not valid YAML: " + e.msg, false);
    }
    if (!ov.value.IsDefined() || ov.value.IsNull()) ov.value = YAML::Node(YAML::NodeType::Null);

    YAML::Node cur = root;
    std::string curPath;
    for (size_t i = 0; i < segments.size(); ++i) {
        const std::string& seg = segments[i];
        const bool last = i + 1 == segments.size();
        const YAML::Node fresh(last ? ov.value
                                    : YAML::Node(isIndex(segments[i + 1]) ? YAML::NodeType::Sequence
                                                                          : YAML::NodeType::Map));
        ov.nodes.push_back(fresh);
        const std::string segPath = isIndex(seg) ? curPath + "[" + seg + "]" : join(curPath, seg);
        if ((cur.IsSequence() || cur.IsNull()) && isIndex(seg)) {
            const size_t index = std::stoul(seg);
            if (index > cur.size())
                fail(at,
                     fmt::format("index {} is past the end of '{}', which has {} elements", index,
                                 curPath, cur.size()),
                     false);
            if (index == cur.size())
                cur.push_back(fresh);
            else if (last)
                cur[index] = fresh;
            if (!last) cur.reset(cur[index]);
        } else if (cur.IsMap() || cur.IsNull()) {
            if (!last && !cur[seg].IsDefined()) cur[seg] = fresh;
            if (last)
                cur[seg] = fresh;
            else
                cur.reset(cur[seg]);
        } else {
            fail(at,
                 fmt::format("cannot set '{}': '{}' (line {}) is {}", concrete, curPath,
                             lineOf(cur, 1), schema::describe(cur)),
                 false);
        }
        curPath = segPath;
    }
}

bool hasRequiredChild(const std::string& path) {
    for (const Key* k : schema::children(path))
        if (k->required) return true;
    return false;
}

YAML::Node Loader::resolveMap(const YAML::Node& in, const Loc& at, const std::string& pattern) {
    if (in.IsDefined() && !in.IsNull() && !in.IsMap())
        fail(at, "expected a map, found " + schema::describe(in));
    std::map<std::string, std::pair<YAML::Node, YAML::Node>> given;  // name -> (key, value)
    if (in.IsMap()) {
        for (const auto& kv : in) {
            const Loc c =
                child(at, kv.first.IsScalar() ? kv.first.Scalar() : "?", kv.first, kv.second);
            if (!kv.first.IsScalar())
                fail(c, "expected a key name, found " + schema::describe(kv.first), false);
            const std::string name = kv.first.Scalar();
            if (given.count(name)) fail(c, fmt::format("duplicate key '{}'", c.path), false);
            if (!schema::find(join(pattern, name)))
                fail(c, unknownKey(pattern, at.path, name), false);
            given[name] = {kv.first, kv.second};
        }
    }
    YAML::Node out(YAML::NodeType::Map);
    for (const Key* key : schema::children(pattern)) {
        const auto g = given.find(key->name());
        YAML::Node value;
        Loc c;
        if (g != given.end()) {
            c = child(at, key->name(), g->second.first, g->second.second);
            value = g->second.second;
        } else {
            c = Loc{join(at.path, key->name()), at.keyLine, at.keyLine, at.override, true};
            if (key->required)
                fail(c, fmt::format("missing required key (expected {}{}: {})",
                                    schema::typeName(key->type),
                                    key->unit.empty() ? "" : " in " + key->unit, key->help));
            if (!key->def.empty()) value = YAML::Load(key->def);
            // An optional map with required keys of its own (a mesh's sequence) is a
            // feature switched on by giving it: absent, it stays absent. So is an
            // optional value without a default (a collider's contact angle).
            if (key->type == Type::Map && hasRequiredChild(key->path)) continue;
            if (key->type != Type::Map && key->type != Type::List && key->def.empty()) continue;
        }
        locs_[c.path] = c;
        out[key->name()] = resolveValue(*key, value, c);
    }
    return out;
}

YAML::Node Loader::resolveValue(const Key& key, const YAML::Node& in, const Loc& at) {
    std::string problem;
    double number = 0;
    long long integer = 0;
    switch (key.type) {
        case Type::Number:
            problem = schema::checkNumber(key, in, &number);
            break;
        case Type::Integer:
            problem = schema::checkInteger(key, in, &integer);
            break;
        case Type::String:
        case Type::Enum:
            problem = schema::checkString(key, in);
            break;
        case Type::List:
            return resolveList(key, in, at);
        case Type::Map:
            return resolveMap(in, at, key.path);
        case Type::Vec3: {
            if (!in.IsSequence() || in.size() != 3)
                fail(at, fmt::format("expected {}, found {}", schema::typeName(key.type),
                                     schema::describe(in)));
            Key component = key;
            component.type = Type::Number;
            YAML::Node out(YAML::NodeType::Sequence);
            int i = 0;
            for (const YAML::Node& x : in) {
                const Loc c = child(at, fmt::format("[{}]", i++), x, x);
                problem = schema::checkNumber(component, x, &number);
                if (!problem.empty()) fail(c, problem);
                locs_[c.path] = c;
                out.push_back(x);
            }
            return out;
        }
    }
    if (!problem.empty()) fail(at, problem);
    return in;
}

YAML::Node Loader::resolveList(const Key& key, const YAML::Node& in, const Loc& at) {
    YAML::Node out(YAML::NodeType::Sequence);
    if (!in.IsDefined() || in.IsNull()) return out;
    if (!in.IsSequence())
        fail(at, fmt::format("expected a list (a YAML sequence), found {}", schema::describe(in)));
    // A list of plain maps (declared as "list[]"), e.g. keyframes.
    if (const Key* element = schema::find(key.path + "[]")) {
        int i = 0;
        for (const YAML::Node& e : in) {
            const Loc c = child(at, fmt::format("[{}]", i++), e, e);
            if (!e.IsMap()) fail(c, "expected " + element->help + " (a map), found " + schema::describe(e));
            locs_[c.path] = c;
            out.push_back(resolveMap(e, c, element->path));
        }
        return out;
    }
    // A list of shapes: each element has exactly one shape key.
    std::vector<std::string> shapes;
    for (const Key* k : schema::children(key.path + "[]")) shapes.push_back(k->name());
    const std::string expected =
        fmt::format("exactly one shape key ({})", fmt::join(shapes, " | "));
    int i = 0;
    for (const YAML::Node& element : in) {
        const Loc e = child(at, fmt::format("[{}]", i++), element, element);
        if (!element.IsMap())
            fail(e, fmt::format("expected a map with {}, found {}", expected,
                                schema::describe(element)));
        if (element.size() != 1) {
            std::vector<std::string> names;
            for (const auto& kv : element) names.push_back(kv.first.as<std::string>("?"));
            fail(e,
                 fmt::format("expected {}, found {}", expected,
                             names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "))));
        }
        const auto kv = *element.begin();
        const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : "?";
        const Loc s = child(e, name, kv.first, kv.second);
        if (!schema::find(key.path + "[]." + name))
            fail(s, unknownKey(key.path + "[]", e.path, name), false);
        locs_[e.path] = e;
        locs_[s.path] = s;
        YAML::Node resolved(YAML::NodeType::Map);
        resolved[name] = resolveMap(kv.second, s, key.path + "[]." + name);
        out.push_back(resolved);
    }
    return out;
}

// ---- the typed scene (every value below was validated by resolveMap) ----

double number(const YAML::Node& n) {
    std::string s = n.Scalar();
    if (s[0] == '+') s.erase(0, 1);
    double v = 0;
    std::from_chars(s.data(), s.data() + s.size(), v);
    return v;
}

int integer(const YAML::Node& n) {
    return int(std::stoll(n.Scalar()));
}

Vec3d vec3(const YAML::Node& n) {
    return {number(n[0]), number(n[1]), number(n[2])};
}

Shape shape(const std::string& kind, const YAML::Node& n) {
    Shape s;
    if (kind == "box") s.kind = ShapeKind::Box, s.min = vec3(n["min"]), s.max = vec3(n["max"]);
    if (kind == "sphere")
        s.kind = ShapeKind::Sphere, s.center = vec3(n["center"]), s.radius = number(n["radius"]);
    if (kind == "half_space")
        s.kind = ShapeKind::HalfSpace, s.point = vec3(n["point"]), s.normal = vec3(n["normal"]);
    return s;
}

// A file named in a scene: a relative path is taken from the scene file's directory.
std::string relativeToScene(const std::string& path, const std::string& sceneFile) {
    namespace fs = std::filesystem;
    const fs::path file = path;
    const fs::path sceneDir = fs::path(sceneFile).parent_path();
    const bool fromFile = !sceneFile.empty() && sceneFile[0] != '<';
    return (file.is_relative() && fromFile ? sceneDir / file : file).lexically_normal().string();
}

// A mesh collider's source.
MeshSource meshSource(const YAML::Node& n, const std::string& sceneFile) {
    MeshSource m;
    m.file = relativeToScene(n["file"].Scalar(), sceneFile);
    m.scale = number(n["scale"]);
    m.offset = vec3(n["offset"]);
    if (n["sequence"].IsDefined()) {
        m.isSequence = true;
        m.sequence.first = integer(n["sequence"]["first"]);
        m.sequence.last = integer(n["sequence"]["last"]);
        m.sequence.fps = number(n["sequence"]["fps"]);
    }
    for (const YAML::Node& k : n["keyframes"]) {
        RigidKeyframe f;
        f.time = number(k["time"]);
        f.translation = vec3(k["translation"]);
        f.rotationAxis = vec3(k["rotation_axis"]);
        f.rotationDegrees = number(k["rotation_degrees"]);
        m.keyframes.push_back(f);
    }
    m.pivot = vec3(n["pivot"]);
    return m;
}

Scene Loader::read(const YAML::Node& r) const {
    Scene s;
    s.sourceFile = source_;
    s.domain.min = vec3(r["domain"]["min"]);
    s.domain.max = vec3(r["domain"]["max"]);
    s.domain.dx = number(r["domain"]["dx"]);
    s.domain.walls = r["domain"]["walls"].Scalar() == "free_slip" ? WallSlip::Free : WallSlip::NoSlip;
    s.time.end = number(r["time"]["end"]);
    s.time.fps = number(r["time"]["fps"]);
    s.gravity = vec3(r["gravity"]);
    s.fluid.density = number(r["fluid"]["density"]);
    s.fluid.surfaceTension = number(r["fluid"]["surface_tension"]);
    s.fluid.viscosity = number(r["fluid"]["viscosity"]);
    s.fluid.curvature.smoothingIterations = integer(r["fluid"]["curvature"]["smoothing_iterations"]);
    s.fluid.curvature.limit = number(r["fluid"]["curvature"]["limit"]);
    s.fluid.curvature.fitRadius = integer(r["fluid"]["curvature"]["fit_radius"]);
    const YAML::Node ce = r["fluid"]["contact_extrapolation"];
    s.fluid.contactExtrapolation.depthVoxels = number(ce["depth"]);
    s.fluid.contactExtrapolation.smoothingIterations = integer(ce["smoothing_iterations"]);
    s.fluid.contactExtrapolation.smoothingBandVoxels = number(ce["smoothing_band"]);
    s.fluid.contactExtrapolation.ghostOffsetVoxels = number(ce["ghost_offset"]);
    for (const YAML::Node& e : r["fluid"]["bodies"]) {
        const auto kv = *e.begin();
        FluidBody b;
        b.shape = shape(kv.first.Scalar(), kv.second);
        b.velocity = vec3(kv.second["velocity"]);
        b.angularVelocity = vec3(kv.second["angular_velocity"]);
        s.fluid.bodies.push_back(b);
    }
    for (const YAML::Node& e : r["fluid"]["emitters"]) {
        const auto kv = *e.begin();
        FluidEmitter m;
        m.name = fmt::format("fluid.emitters[{}].{}", s.fluid.emitters.size(), kv.first.Scalar());
        m.shape = shape(kv.first.Scalar(), kv.second);
        m.velocity = vec3(kv.second["velocity"]);
        m.start = number(kv.second["start"]);
        m.end = number(kv.second["end"]);
        m.rate = number(kv.second["rate"]);
        s.fluid.emitters.push_back(m);
    }
    for (const YAML::Node& e : r["colliders"]) {
        const auto kv = *e.begin();
        Collider c;
        c.name = fmt::format("colliders[{}].{}", s.colliders.size(), kv.first.Scalar());
        c.shape = shape(kv.first.Scalar(), kv.second);
        if (kv.first.Scalar() == "mesh") c.isMesh = true, c.mesh = meshSource(kv.second, source_);
        c.roughness.viscosityMultiplier = number(kv.second["roughness"]["viscosity_multiplier"]);
        c.roughness.bandVoxels = number(kv.second["roughness"]["band_voxels"]);
        if (kv.second["contact_angle"].IsDefined())
            c.contactAngleDegrees = number(kv.second["contact_angle"]);
        for (const YAML::Node& g : kv.second["contact_angle_regions"]) {
            const auto rg = *g.begin();
            Collider::ContactAngleRegion region;
            region.name = fmt::format("{}.contact_angle_regions[{}].{}", c.name, c.contactAngleRegions.size(),
                                      rg.first.Scalar());
            region.shape = shape(rg.first.Scalar(), rg.second);
            region.degrees = number(rg.second["contact_angle"]);
            c.contactAngleRegions.push_back(region);
        }
        if (kv.second["contact_angle_vertices"].IsDefined())
            c.contactAngleVertices = relativeToScene(kv.second["contact_angle_vertices"].Scalar(), source_);
        s.colliders.push_back(c);
    }
    const YAML::Node v = r["solver"];
    s.solver.transfer = v["transfer"].Scalar() == "flip" ? Transfer::Flip : Transfer::Apic;
    s.solver.flipRatio = number(v["flip_ratio"]);
    s.solver.cfl = number(v["cfl"]);
    s.solver.capillaryCfl = number(v["capillary_cfl"]);
    s.solver.maxSubsteps = integer(v["max_substeps"]);
    s.solver.particlesPerCell = integer(v["particles_per_cell"]);
    s.solver.minParticlesPerCell = integer(v["min_particles_per_cell"]);
    s.solver.maxParticlesPerCell = integer(v["max_particles_per_cell"]);
    s.solver.particleRadius = number(v["particle_radius"]);
    s.solver.particleSearchRadius = number(v["particle_search_radius"]);
    s.solver.pressureRtol = number(v["pressure_rtol"]);
    s.solver.viscosityRtol = number(v["viscosity_rtol"]);
    s.solver.densityCorrection = number(v["density_correction"]);
    s.output.dir = r["output"]["dir"].Scalar();
    s.output.every = integer(r["output"]["every"]);
    s.output.diagnosticGrids = r["output"]["grids"].Scalar() == "diagnostic";
    return s;
}

std::string str(const Vec3d& v) {
    return fmt::format("[{}, {}, {}]", v[0], v[1], v[2]);
}

// The key to blame for a conflict between two keys: the one the user gave.
const Loc& blame(const Loc& a, const Loc& b) {
    return a.isDefault && !b.isDefault ? b : a;
}

// Volume of the part of `s` (a box or a sphere) inside [lo, hi], boxes exactly, spheres
// bounded by their clipped bounding box; 0 when it lies entirely outside.
double volumeInside(const Shape& s, const Vec3d& lo, const Vec3d& hi) {
    const double r = s.radius;
    const Vec3d bmin =
        s.kind == ShapeKind::Box ? s.min : Vec3d{s.center[0] - r, s.center[1] - r, s.center[2] - r};
    const Vec3d bmax =
        s.kind == ShapeKind::Box ? s.max : Vec3d{s.center[0] + r, s.center[1] + r, s.center[2] + r};
    double box = 1, gap2 = 0;
    for (int a = 0; a < 3; ++a) {
        box *= std::max(0.0, std::min(bmax[a], hi[a]) - std::max(bmin[a], lo[a]));
        const double g = std::max({0.0, lo[a] - s.center[a], s.center[a] - hi[a]});
        gap2 += g * g;
    }
    if (s.kind == ShapeKind::Box) return box;
    return gap2 < r * r ? std::min(box, 4.0 / 3.0 * kPi * r * r * r) : 0.0;
}

// What the scene alone can say about a mesh collider (the files are checked when they
// are read, geometry/collider_motion.h).
void Loader::checkMeshSource(Collider& c) const {
    MeshSource& m = c.mesh;
    if (m.isSequence && !m.keyframes.empty())
        fail(loc(c.name + ".keyframes"),
             "expected either a sequence or keyframes, found both (a sequence carries its own motion)");
    if (m.isSequence && m.sequence.last < m.sequence.first)
        fail(loc(c.name + ".sequence.last"),
             fmt::format("expected last >= first, found {} < {}", m.sequence.last, m.sequence.first));
    for (size_t i = 0; i < m.keyframes.size(); ++i) {
        const std::string path = fmt::format("{}.keyframes[{}]", c.name, i);
        Vec3d& a = m.keyframes[i].rotationAxis;
        const double length = std::hypot(a[0], a[1], a[2]);
        if (!(length > 0) || !std::isfinite(length))
            fail(loc(path + ".rotation_axis"), fmt::format("expected a non-zero axis, found {}", str(a)));
        for (double& x : a) x /= length;
        if (i > 0 && !(m.keyframes[i].time > m.keyframes[i - 1].time))
            fail(loc(path + ".time"), fmt::format("expected keyframe times to increase, found {} after {}",
                                                  m.keyframes[i].time, m.keyframes[i - 1].time));
    }
}

void Loader::check(Scene& s) const {
    const char* axis = "xyz";
    auto checkBox = [&](const std::string& path, const Vec3d& min, const Vec3d& max,
                        const char* what) {
        for (int a = 0; a < 3; ++a)
            if (!(max[a] > min[a]))
                fail(blame(loc(path + ".max"), loc(path + ".min")),
                     fmt::format(
                         "expected {}max > {}min on every axis, found max {} <= min {} along {}",
                         what, what, max[a], min[a], axis[a]));
    };
    checkBox("domain", s.domain.min, s.domain.max, "domain.");
    for (size_t i = 0; i < s.fluid.bodies.size(); ++i) {
        const Shape& b = s.fluid.bodies[i].shape;
        const std::string path =
            fmt::format("fluid.bodies[{}].{}", i, b.kind == ShapeKind::Box ? "box" : "sphere");
        if (b.kind == ShapeKind::Box) checkBox(path, b.min, b.max, "");
        if (volumeInside(b, s.domain.min, s.domain.max) <= 0)
            fail(loc(path), fmt::format("the fluid body lies entirely outside the domain {} .. {}",
                                        str(s.domain.min), str(s.domain.max)));
    }
    for (const FluidEmitter& m : s.fluid.emitters) {
        if (m.shape.kind == ShapeKind::Box) checkBox(m.name, m.shape.min, m.shape.max, "");
        if (m.end < m.start)
            fail(blame(loc(m.name + ".end"), loc(m.name + ".start")),
                 fmt::format("expected end >= start, found end {} < start {}", m.end, m.start));
        if (volumeInside(m.shape, s.domain.min, s.domain.max) <= 0)
            fail(loc(m.name), fmt::format("the emitter lies entirely outside the domain {} .. {}",
                                          str(s.domain.min), str(s.domain.max)));
    }
    for (Collider& c : s.colliders) {
        for (const Collider::ContactAngleRegion& r : c.contactAngleRegions)
            if (r.shape.kind == ShapeKind::Box) checkBox(r.name, r.shape.min, r.shape.max, "");
        if ((!c.contactAngleRegions.empty() || !c.contactAngleVertices.empty()) && !c.contactAngleDegrees)
            fail(loc(c.name + (c.contactAngleRegions.empty() ? ".contact_angle_vertices"
                                                              : ".contact_angle_regions")),
                 "expected the collider's contact_angle too: it holds wherever no region or vertex value "
                 "does (add e.g. contact_angle: 90)");
        if (c.isMesh) {
            checkMeshSource(c);
            continue;
        }
        if (c.shape.kind == ShapeKind::Box) checkBox(c.name, c.shape.min, c.shape.max, "");
        if (c.shape.kind != ShapeKind::HalfSpace) continue;
        Vec3d& n = c.shape.normal;
        const double length = std::hypot(n[0], n[1], n[2]);
        if (!(length > 0) || !std::isfinite(length))
            fail(loc(c.name + ".normal"),
                 fmt::format("expected a non-zero normal, found {}", str(n)));
        for (double& x : n) x /= length;
    }
    const Scene::Solver& v = s.solver;
    if (v.minParticlesPerCell > v.maxParticlesPerCell)
        fail(blame(loc("solver.min_particles_per_cell"), loc("solver.max_particles_per_cell")),
             fmt::format("expected min_particles_per_cell <= max_particles_per_cell, found {} > {}",
                         v.minParticlesPerCell, v.maxParticlesPerCell));
    if (v.particlesPerCell < v.minParticlesPerCell || v.particlesPerCell > v.maxParticlesPerCell)
        fail(loc("solver.particles_per_cell"),
             fmt::format(
                 "expected a value within [min_particles_per_cell, max_particles_per_cell] = "
                 "[{}, {}], found {}",
                 v.minParticlesPerCell, v.maxParticlesPerCell, v.particlesPerCell));
    if (v.particleSearchRadius < v.particleRadius)
        fail(blame(loc("solver.particle_search_radius"), loc("solver.particle_radius")),
             fmt::format("expected particle_search_radius >= particle_radius, found {} < {}",
                         v.particleSearchRadius, v.particleRadius));

    // Memory: particles and per-cell grid/matrix storage for every fluid cell.
    const double dx = s.domain.dx, gib = 1024.0 * 1024.0 * 1024.0;
    double fluidCells = 0;
    for (const FluidBody& b : s.fluid.bodies)
        fluidCells += volumeInside(b.shape, s.domain.min, s.domain.max) / (dx * dx * dx);
    for (const FluidEmitter& m : s.fluid.emitters)  // what they add by time.end
        fluidCells += m.rate * std::max(0.0, std::min(m.end, s.time.end) - m.start) / (dx * dx * dx);
    const double bytes = fluidCells * (v.particlesPerCell * 72.0 + 400.0);
    const double physical = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
    if (physical > 0 && bytes > 0.8 * physical)
        fail(loc("domain.dx"),
             fmt::format(
                 "the run needs about {:.3g} GiB ({:.3g} fluid cells x ({} particles x 72 B + "
                 "400 B)), more than 80% of this machine's {:.1f} GiB of physical memory; "
                 "use a larger dx",
                 bytes / gib, fluidCells, v.particlesPerCell, physical / gib));
    // Index range: OpenVDB coordinates and PETSc row numbers.
    double total = 1;
    for (int a = 0; a < 3; ++a) {
        const double n = std::ceil((s.domain.max[a] - s.domain.min[a]) / dx);
        total *= n;
        if (n > std::ldexp(1.0, 20))
            fail(loc("domain.dx"), fmt::format("the domain is {:.0f} cells along {}, more than the "
                                               "index limit 2^20; use a larger dx",
                                               n, axis[a]));
    }
    if (total > std::ldexp(1.0, 40))
        fail(loc("domain.dx"), fmt::format("the domain has {:.3g} cells, more than the index limit "
                                           "2^40; use a larger dx",
                                           total));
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
