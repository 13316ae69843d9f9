// The declared scene schema (see scene_schema.h and the layout in scene.h) and the checks
// of single values against it.
#include "capillary/core/scene_schema.h"

#include "capillary/core/scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

namespace capillary {
namespace schema {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Range kAny{-kInf, kInf};
const Range kPositive{0, kInf, /*loOpen=*/true};
const Range kNonNegative{0, kInf};
const Range kAtLeastOne{1, kInf};

std::vector<Key> declare() {
    using T = Type;
    const bool req = true, opt = false;
    auto k = [](std::string path, T type, std::string unit, bool required, std::string def,
                Range range, std::string help) {
        return Key{std::move(path), type,  std::move(unit), required,
                   std::move(def),  range, /*choices=*/{},  std::move(help)};
    };
    // The initial motion of a fluid body, the same for every body shape.
    auto motion = [&](const std::string& shape) {
        return std::vector<Key>{
            k(shape + ".velocity", T::Vec3, "m/s", opt, "[0, 0, 0]", kAny, "initial velocity"),
            k(shape + ".angular_velocity", T::Vec3, "rad/s", opt, "[0, 0, 0]", kAny,
              "initial angular velocity about the body's centre"),
        };
    };
    // The skin roughness of a collider, the same for every collider shape (the talk §2).
    auto roughness = [&](const std::string& shape) {
        return std::vector<Key>{
            k(shape + ".roughness", T::Map, "", opt, "", kAny,
              "viscosity raised near this collider to mimic a rough surface (the talk, Fig. 2c)"),
            k(shape + ".roughness.viscosity_multiplier", T::Number, "", opt, "1", kPositive,
              "fluid.viscosity is multiplied by this within band_voxels of the surface "
              "(the talk: 10)"),
            k(shape + ".roughness.band_voxels", T::Number, "cells", opt, "1", kNonNegative,
              "width of the band outside the collider surface, in voxels (inside counts too)"),
        };
    };
    // The wetting of a collider (DESIGN stage 4, levelset/contact_angle.h).
    auto wetting = [&](const std::string& shape) {
        return std::vector<Key>{
            k(shape + ".contact_angle", T::Number, "deg", opt, "", Range{0, 180},
              "static contact angle of water on this collider, through the liquid (0 wets "
              "fully, 90 neutral, above 90 hydrophobic); absent: no extrapolation into the "
              "solid, which reads as strongly hydrophobic (the talk's Fig. 2a)"),
            k(shape + ".contact_angle_regions", T::List, "", opt, "", kAny,
              "parts of the surface with their own contact angle (lips, hair); each element "
              "has one shape key: box | sphere; the first region holding a surface point "
              "wins, contact_angle holds elsewhere (meshes: regions hold rest points, "
              "scale*file+offset before any motion, so they move with the skin)"),
            k(shape + ".contact_angle_regions[].box", T::Map, "", opt, "", kAny,
              "the surface inside an axis-aligned box"),
            k(shape + ".contact_angle_regions[].box.min", T::Vec3, "m", req, "", kAny,
              "lower corner"),
            k(shape + ".contact_angle_regions[].box.max", T::Vec3, "m", req, "", kAny,
              "upper corner; > min on each axis"),
            k(shape + ".contact_angle_regions[].box.contact_angle", T::Number, "deg", req, "",
              Range{0, 180}, "contact angle of the surface inside the box"),
            k(shape + ".contact_angle_regions[].sphere", T::Map, "", opt, "", kAny,
              "the surface inside a ball"),
            k(shape + ".contact_angle_regions[].sphere.center", T::Vec3, "m", req, "", kAny,
              "centre"),
            k(shape + ".contact_angle_regions[].sphere.radius", T::Number, "m", req, "", kPositive,
              "radius"),
            k(shape + ".contact_angle_regions[].sphere.contact_angle", T::Number, "deg", req, "",
              Range{0, 180}, "contact angle of the surface inside the ball"),
        };
    };
    std::vector<Key> v = {
        k("domain", T::Map, "", req, "", kAny, "the simulation box, a grid of cubic cells"),
        k("domain.min", T::Vec3, "m", req, "", kAny, "lower corner of the domain"),
        k("domain.max", T::Vec3, "m", req, "", kAny, "upper corner; > domain.min on each axis"),
        k("domain.dx", T::Number, "m", req, "", kPositive, "cell size"),
        k("domain.walls", T::Enum, "", opt, "no_slip", kAny,
          "viscous condition on the domain walls: no_slip (a tank) or free_slip (symmetry "
          "planes, e.g. an octant of a drop); walls never let fluid through"),
        k("time", T::Map, "", opt, "", kAny, "simulated time span and output frame rate"),
        k("time.end", T::Number, "s", opt, "1.0", kNonNegative, "simulated time of the last frame"),
        k("time.fps", T::Number, "1/s", opt, "24", kPositive, "output frames per simulated second"),
        k("gravity", T::Vec3, "m/s^2", opt, "[0, -9.81, 0]", kAny, "gravitational acceleration"),
        k("fluid", T::Map, "", opt, "", kAny, "the liquid and where it starts"),
        k("fluid.density", T::Number, "kg/m^3", opt, "1000", kPositive, "liquid density"),
        k("fluid.surface_tension", T::Number, "N/m", opt, "0", kNonNegative,
          "surface tension coefficient sigma (water 0.072); 0 switches surface tension off"),
        k("fluid.viscosity", T::Number, "Pa s", opt, "0", kNonNegative,
          "dynamic viscosity mu (water 1.0e-3); 0 switches the viscosity stage off"),
        k("fluid.curvature", T::Map, "", opt, "", kAny,
          "how the curvature of the fluid SDF is computed (used when surface_tension > 0)"),
        k("fluid.curvature.smoothing_iterations", T::Integer, "", opt, "0", kNonNegative,
          "mean-filter (3x3x3) passes over the fluid SDF before its curvature is taken"),
        k("fluid.curvature.fit_radius", T::Integer, "cells", opt, "2", Range{0, 4},
          "curvature of a least-squares paraboloid through the surface within this many "
          "voxels (0 = central differences of the SDF)"),
        k("fluid.curvature.limit", T::Number, "1/cells", opt, "2", kPositive,
          "|curvature| is clamped to limit/dx (2: a sphere one voxel in radius)"),
        k("fluid.contact_extrapolation", T::Map, "", opt, "", kAny,
          "how the fluid SDF is continued into colliders that have a contact_angle "
          "(the talk's Algorithm 1)"),
        k("fluid.contact_extrapolation.depth", T::Number, "cells", opt, "4", kPositive,
          "extrapolate into solid voxels whose fluid distance is below depth*dx (the talk: 4)"),
        k("fluid.contact_extrapolation.smoothing_iterations", T::Integer, "", opt, "0",
          kNonNegative,
          "Gaussian passes over the extrapolated SDF inside the solid near its "
          "surface (the talk: 1; measured to bias sessile drops hydrophobic, so 0)"),
        k("fluid.contact_extrapolation.smoothing_band", T::Number, "cells", opt, "2", kNonNegative,
          "the smoothing acts within this many voxels of the solid surface"),
        k("fluid.contact_extrapolation.ghost_offset", T::Number, "cells", opt, "0.5", kNonNegative,
          "distance between the particle surface and the particles the ghost "
          "images beyond a wetting wall continue; their shear is corrected for the surface's "
          "curvature across the wall by it (0 = sheared at the contact angle itself; 0.5 measured "
          "for particle_radius 1, docs/method-notes.md)"),
        k("fluid.bodies", T::List, "", opt, "", kAny,
          "initial fluid regions; each element has one shape key: box | sphere"),
        k("fluid.bodies[].box", T::Map, "", opt, "", kAny, "an axis-aligned box of liquid"),
        k("fluid.bodies[].box.min", T::Vec3, "m", req, "", kAny, "lower corner"),
        k("fluid.bodies[].box.max", T::Vec3, "m", req, "", kAny,
          "upper corner; > min on each axis"),
    };
    auto add = [&](std::vector<Key> more) { v.insert(v.end(), more.begin(), more.end()); };
    add(motion("fluid.bodies[].box"));
    add({
        k("fluid.bodies[].sphere", T::Map, "", opt, "", kAny, "a ball of liquid"),
        k("fluid.bodies[].sphere.center", T::Vec3, "m", req, "", kAny, "centre"),
        k("fluid.bodies[].sphere.radius", T::Number, "m", req, "", kPositive, "radius"),
    });
    add(motion("fluid.bodies[].sphere"));
    // What an emitter does, the same for every emitter shape (particles/emitters.h).
    auto emission = [&](const std::string& shape) {
        return std::vector<Key>{
            k(shape + ".velocity", T::Vec3, "m/s", opt, "[0, 0, 0]", kAny,
              "velocity of the emitted liquid"),
            k(shape + ".start", T::Number, "s", opt, "0", kNonNegative, "time the emission starts"),
            k(shape + ".end", T::Number, "s", opt, "1e9", kNonNegative,
              "time the emission stops (>= start; the default 1e9 is effectively never)"),
            k(shape + ".rate", T::Number, "m^3/s", req, "", kPositive,
              "volume of liquid added per second while emitting"),
        };
    };
    add({
        k("fluid.emitters", T::List, "", opt, "", kAny,
          "sources of liquid between their start and end times (particles/emitters.h); "
          "each element has one shape key: box | sphere"),
        k("fluid.emitters[].box", T::Map, "", opt, "", kAny, "emits inside an axis-aligned box"),
        k("fluid.emitters[].box.min", T::Vec3, "m", req, "", kAny, "lower corner"),
        k("fluid.emitters[].box.max", T::Vec3, "m", req, "", kAny,
          "upper corner; > min on each axis"),
    });
    add(emission("fluid.emitters[].box"));
    add({
        k("fluid.emitters[].sphere", T::Map, "", opt, "", kAny, "emits inside a ball"),
        k("fluid.emitters[].sphere.center", T::Vec3, "m", req, "", kAny, "centre"),
        k("fluid.emitters[].sphere.radius", T::Number, "m", req, "", kPositive, "radius"),
    });
    add(emission("fluid.emitters[].sphere"));
    add({
        k("colliders", T::List, "", opt, "", kAny,
          "solids; each element has one shape key: box | sphere | half_space | mesh"),
        k("colliders[].box", T::Map, "", opt, "", kAny, "a solid axis-aligned box"),
        k("colliders[].box.min", T::Vec3, "m", req, "", kAny, "lower corner"),
        k("colliders[].box.max", T::Vec3, "m", req, "", kAny, "upper corner; > min on each axis"),
    });
    add(roughness("colliders[].box"));
    add(wetting("colliders[].box"));
    add({
        k("colliders[].sphere", T::Map, "", opt, "", kAny, "a solid ball"),
        k("colliders[].sphere.center", T::Vec3, "m", req, "", kAny, "centre"),
        k("colliders[].sphere.radius", T::Number, "m", req, "", kPositive, "radius"),
    });
    add(roughness("colliders[].sphere"));
    add(wetting("colliders[].sphere"));
    add({
        k("colliders[].half_space", T::Map, "", opt, "", kAny,
          "solid on the side the normal points away from"),
        k("colliders[].half_space.point", T::Vec3, "m", req, "", kAny, "a point on the plane"),
        k("colliders[].half_space.normal", T::Vec3, "", req, "", kAny,
          "plane normal pointing into the air, non-zero (normalised on load)"),
    });
    add(roughness("colliders[].half_space"));
    add(wetting("colliders[].half_space"));
    add({
        k("colliders[].mesh", T::Map, "", opt, "", kAny,
          "a triangle-mesh solid (OFF, OBJ, PLY, STL), static, a numbered sequence, or moved "
          "by rigid keyframes (geometry/collider_motion.h)"),
        k("colliders[].mesh.file", T::String, "", req, "", kAny,
          "mesh file, relative to the scene file's directory; with sequence, a pattern with "
          "one integer field (head.%04d.obj)"),
        k("colliders[].mesh.scale", T::Number, "", opt, "1", kPositive,
          "world position = scale * file position + offset (head.off is 17.4 units tall: "
          "0.0138 makes it 24 cm)"),
        k("colliders[].mesh.offset", T::Vec3, "m", opt, "[0, 0, 0]", kAny, "added after scaling"),
        k("colliders[].mesh.sequence", T::Map, "", opt, "", kAny,
          "a numbered sequence of meshes with one topology; vertices move linearly between "
          "frames"),
        k("colliders[].mesh.sequence.first", T::Integer, "", req, "", kNonNegative,
          "first frame number, shown at t = 0"),
        k("colliders[].mesh.sequence.last", T::Integer, "", req, "", kNonNegative,
          "last frame number (>= first), held after it"),
        k("colliders[].mesh.sequence.fps", T::Number, "1/s", opt, "24", kPositive,
          "frames of the sequence per second"),
        k("colliders[].mesh.keyframes", T::List, "", opt, "", kAny,
          "rigid poses at increasing times (rotation about pivot, then translation); "
          "translation linear and rotation slerped between them, held outside"),
        k("colliders[].mesh.keyframes[]", T::Map, "", opt, "", kAny, "a rigid pose"),
        k("colliders[].mesh.keyframes[].time", T::Number, "s", req, "", kAny, "when"),
        k("colliders[].mesh.keyframes[].translation", T::Vec3, "m", opt, "[0, 0, 0]", kAny,
          "displacement from the rest position"),
        k("colliders[].mesh.keyframes[].rotation_axis", T::Vec3, "", opt, "[0, 0, 1]", kAny,
          "axis of the rotation from rest, non-zero (normalised on load)"),
        k("colliders[].mesh.keyframes[].rotation_degrees", T::Number, "deg", opt, "0", kAny,
          "angle of the rotation from rest, right-handed about the axis"),
        k("colliders[].mesh.pivot", T::Vec3, "m", opt, "[0, 0, 0]", kAny,
          "centre of the keyframes' rotations (world, after scale and offset)"),
    });
    add(roughness("colliders[].mesh"));
    add(wetting("colliders[].mesh"));
    add({
        k("colliders[].mesh.contact_angle_vertices", T::String, "", opt, "", kAny,
          "a text file (relative to the scene file) of one contact angle in deg per vertex "
          "of the mesh file, in its order ('#' starts a comment); interpolated over each "
          "triangle, it overrides contact_angle and the regions (a sequence: per vertex of "
          "every frame)"),
    });
    add({
        k("solver", T::Map, "", opt, "", kAny, "numerical parameters"),
        k("solver.transfer", T::Enum, "", opt, "apic", kAny, "particle/grid velocity transfer"),
        k("solver.flip_ratio", T::Number, "", opt, "0.95", Range{0, 1},
          "FLIP/PIC blend, 1 = pure FLIP (only with transfer: flip)"),
        k("solver.cfl", T::Number, "cells", opt, "1.0", Range{0, 10, /*loOpen=*/true},
          "voxels a particle may move per substep"),
        k("solver.capillary_cfl", T::Number, "", opt, "1.0", Range{0, 10, /*loOpen=*/true},
          "c in the capillary time-step limit dt <= c sqrt(rho dx^3 / (2 pi sigma)); "
          "stable to 4 with the fitted curvature (docs/surface-tension.md)"),
        k("solver.max_substeps", T::Integer, "1/frame", opt, "1000", kAtLeastOne,
          "most substeps per frame: dt never drops below frame/max_substeps (stats mark such steps "
          "dt_limit=max_substeps)"),
        k("solver.particles_per_cell", T::Integer, "", opt, "8", kAtLeastOne,
          "seeding density; within [min, max]_particles_per_cell"),
        k("solver.min_particles_per_cell", T::Integer, "", opt, "0", kNonNegative,
          "reseeding adds particles to fluid cells with fewer"),
        k("solver.max_particles_per_cell", T::Integer, "", opt, "16", kAtLeastOne,
          "reseeding moves the excess of cells with more to their emptiest neighbours"),
        k("solver.particle_radius", T::Number, "cells", opt, "1.0", kPositive,
          "particle radius r of the fluid surface (Zhu-Bridson), in voxels"),
        k("solver.particle_search_radius", T::Number, "cells", opt, "2.0", kPositive,
          "kernel search radius R >= particle_radius, in voxels"),
        k("solver.density_correction", T::Number, "1/substep", opt, "0.1", Range{0, 1},
          "fraction of the particle-density error removed per substep by the pressure "
          "solve's target divergence (0 = off)"),
        k("solver.pressure_rtol", T::Number, "", opt, "1e-8", Range{0, 1, true, true},
          "pressure KSP relative tolerance (-pressure_ksp_rtol overrides)"),
        k("solver.viscosity_rtol", T::Number, "", opt, "1e-6", Range{0, 1, true, true},
          "viscosity KSP relative tolerance (-viscosity_ksp_rtol overrides)"),
        k("output", T::Map, "", opt, "", kAny, "what is written where"),
        k("output.dir", T::String, "", opt, "out", kAny, "output directory (--out overrides)"),
        k("output.every", T::Integer, "frames", opt, "1", kAtLeastOne, "write every n-th frame"),
        k("output.grids", T::Enum, "", opt, "standard", kAny,
          "grids in each frame: standard (surface, pressure, particles) or diagnostic (also "
          "surface_wetted, curvature and curvature_across_walls in 1/m, and the cell-centred "
          "velocity in m/s)"),
    });
    for (Key& key : v) {
        if (key.path == "solver.transfer") key.choices = {"apic", "flip"};
        if (key.path == "domain.walls") key.choices = {"no_slip", "free_slip"};
        if (key.path == "output.grids") key.choices = {"standard", "diagnostic"};
    }
    return v;
}

bool isNonFiniteSpelling(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s.find("inf") != std::string::npos || s.find("nan") != std::string::npos;
}

// Whether `node` is a plain (unquoted) scalar; if not, says so in `problem`.
bool plainScalar(const Key& key, const YAML::Node& node, std::string* problem) {
    if (node.IsScalar() && node.Tag() != "!") return true;
    *problem = fmt::format("expected {}, found {}", typeName(key.type), describe(node));
    return false;
}

}  // namespace

bool Range::contains(double v) const {
    return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
}

std::string Range::str() const {
    if (std::isinf(lo) && std::isinf(hi)) return "any";
    return fmt::format("{}{:g}, {:g}{}", loOpen || std::isinf(lo) ? '(' : '[', lo, hi,
                       hiOpen || std::isinf(hi) ? ')' : ']');
}

std::string Key::name() const { return path.substr(path.find_last_of(".") + 1); }

const std::vector<Key>& keys() {
    static const std::vector<Key> all = declare();
    return all;
}

const Key* find(const std::string& path) {
    for (const Key& k : keys())
        if (k.path == path) return &k;
    return nullptr;
}

std::vector<const Key*> children(const std::string& path) {
    std::vector<const Key*> out;
    const std::string prefix = path.empty() ? "" : path + ".";
    for (const Key& k : keys()) {
        if (k.path.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string rest = k.path.substr(prefix.size());
        if (rest.find_first_of(".[") == std::string::npos) out.push_back(&k);
    }
    return out;
}

const char* typeName(Type t) {
    switch (t) {
        case Type::Number:
            return "a number";
        case Type::Integer:
            return "an integer";
        case Type::String:
            return "a string";
        case Type::Enum:
            return "one of";
        case Type::Vec3:
            return "a vec3 [x, y, z] of 3 numbers";
        case Type::List:
            return "a list";
        case Type::Map:
            return "a map";
    }
    return "?";
}

std::string describe(const YAML::Node& node) {
    if (!node.IsDefined() || node.IsNull()) return "null";
    if (node.IsScalar())
        return fmt::format("{}'{}'", node.Tag() == "!" ? "quoted string " : "", node.Scalar());
    if (node.IsSequence()) return fmt::format("a sequence of {} entries", node.size());
    return fmt::format("a map of {} keys", node.size());
}

std::string checkNumber(const Key& key, const YAML::Node& node, double* value) {
    std::string problem;
    if (!plainScalar(key, node, &problem)) return problem;
    std::string s = node.Scalar();
    if (!s.empty() && s[0] == '+') s.erase(0, 1);
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec == std::errc() && end == s.data() + s.size() && std::isfinite(v)) {
        if (!key.range.contains(v))
            return fmt::format("expected a number in {} {}, found {}", key.range.str(), key.unit,
                               node.Scalar());
        *value = v;
        return "";
    }
    if (isNonFiniteSpelling(s))
        return fmt::format("expected a finite number, found {}", describe(node));
    return fmt::format("expected a number, found {}", describe(node));
}

std::string checkInteger(const Key& key, const YAML::Node& node, long long* value) {
    std::string problem;
    if (!plainScalar(key, node, &problem)) return problem;
    std::string s = node.Scalar();
    if (!s.empty() && s[0] == '+') s.erase(0, 1);
    long long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || v > std::numeric_limits<int>::max() ||
        v < std::numeric_limits<int>::min())
        return fmt::format("expected an integer, found {}", describe(node));
    if (!key.range.contains(double(v)))
        return fmt::format("expected an integer in {}, found {}", key.range.str(), v);
    *value = v;
    return "";
}

std::string checkString(const Key& key, const YAML::Node& node) {
    if (!node.IsScalar())
        return fmt::format("expected {}, found {}",
                           key.type == Type::Enum ? "a string" : typeName(key.type),
                           describe(node));
    if (key.choices.empty()) return "";
    const std::string& s = node.Scalar();
    if (std::find(key.choices.begin(), key.choices.end(), s) != key.choices.end()) return "";
    const std::string guess = closest(s, key.choices);
    return fmt::format("expected one of {}, found '{}'{}", fmt::join(key.choices, " | "), s,
                       guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess));
}

std::string closest(const std::string& word, const std::vector<std::string>& candidates) {
    auto distance = [](const std::string& a, const std::string& b) {  // Levenshtein
        std::vector<size_t> row(b.size() + 1);
        for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
        for (size_t i = 1; i <= a.size(); ++i) {
            size_t diag = row[0];
            row[0] = i;
            for (size_t j = 1; j <= b.size(); ++j) {
                const size_t up = row[j];
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
                diag = up;
            }
        }
        return row[b.size()];
    };
    std::string best;
    size_t bestDistance = std::max<size_t>(2, word.size() / 3) + 1;  // "small" edit distance
    for (const std::string& c : candidates) {
        const size_t d = distance(word, c);
        if (d < bestDistance) best = c, bestDistance = d;
    }
    return best;
}

}  // namespace schema

namespace {

const char* shortTypeName(schema::Type t) {
    static const char* const names[] = {"number", "integer", "string", "enum",
                                        "vec3",   "list",    "map"};
    return names[int(t)];
}

// What the scene gets when it leaves `k` out: "required", "[]" for lists, "" for none.
std::string defaultOf(const schema::Key& k) {
    if (k.required) return "required";
    if (k.type == schema::Type::List) return "[]";
    return k.def;
}

// The values `k` accepts beyond its type: a numeric range, enum choices, or the keys of a
// list's elements (its shape keys); empty when the type says it all.
std::vector<std::string> allowedOf(const schema::Key& k) {
    if (k.type == schema::Type::Number || k.type == schema::Type::Integer) return {k.range.str()};
    if (k.type == schema::Type::Enum) return k.choices;
    std::vector<std::string> names;
    if (k.type == schema::Type::List)
        for (const schema::Key* c : schema::children(k.path + "[]")) names.push_back(c->name());
    return names;
}

// Text that GitHub-flavoured Markdown shows as written inside a table cell.
std::string markdownCell(const std::string& s) {
    std::string out;
    for (const char c : s) {
        if (c == '|')
            out += "\\|";
        else if (c == '*')
            out += "\\*";
        else if (c == '<')
            out += "&lt;";
        else
            out += c;
    }
    return out;
}

// Code spans take no backslash escapes; only the table's own `|` needs one.
std::string markdownCode(const std::string& s) {
    if (s.empty()) return "";
    std::string out = "`";
    for (const char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out + "`";
}

}  // namespace

std::string sceneSchemaHelp() {
    std::string out = fmt::format("# {:<37} {:<8} {:<8} {:<14} {:<22} {}\n", "key", "type", "unit",
                                  "default", "range", "help");
    for (const schema::Key& k : schema::keys()) {
        const std::string def = defaultOf(k);
        const std::vector<std::string> allowed = allowedOf(k);
        out +=
            fmt::format("{:<39} {:<8} {:<8} {:<14} {:<22} {}\n", k.path, shortTypeName(k.type),
                        k.unit.empty() ? "-" : k.unit, def.empty() ? "-" : def,
                        allowed.empty() ? "-" : fmt::format("{}", fmt::join(allowed, "|")), k.help);
    }
    return out;
}

std::string sceneSchemaMarkdown() {
    std::string out =
        "# Scene reference\n\n"
        "Every key a scene file may hold, generated from the declared schema\n"
        "(`lib/capillary/core/scene_schema.cpp`) by\n"
        "`capillary-run --help-scene --format markdown > docs/scene-reference.md`.\n\n"
        "- Scenes are YAML in SI units (m, s, kg, Pa, N/m); angles are in degrees, and a unit\n"
        "  of *cells* counts voxels of `domain.dx`.\n"
        "- An unknown key, a wrong type or a value outside its range is an error naming the\n"
        "  file, the line and the key, before anything is written.\n"
        "- `capillary-run SCENE.yaml --set key.path=value` overrides a key, the value read as\n"
        "  YAML (`--set solver.cfl=0.5`, `--set gravity=[0,0,0]`); list elements are\n"
        "  addressed by index there (`--set fluid.bodies.0.sphere.radius=0.002`).\n"
        "- Below, the elements of a list are written `list[]`: `fluid.bodies[].sphere.radius`\n"
        "  is the radius of a sphere in the list `fluid.bodies`. An element of a list of\n"
        "  shapes (bodies, emitters, colliders, regions) holds exactly one shape key.\n"
        "- No default: a map's keys have their own; `contact_angle` and\n"
        "  `contact_angle_vertices` left out leave that feature off.\n";
    for (const schema::Key* top : schema::children("")) {
        std::string about = top->help;
        if (!about.empty()) about[0] = char(std::toupper((unsigned char)about[0]));
        out += fmt::format("\n## `{}`\n\n{}.\n\n", top->path, about);
        out +=
            "| key | type | unit | default | range / choices | meaning |\n"
            "|---|---|---|---|---|---|\n";
        for (const schema::Key& k : schema::keys()) {
            const bool inside = k.path == top->path || k.path.rfind(top->path + ".", 0) == 0 ||
                                k.path.rfind(top->path + "[]", 0) == 0;
            if (!inside || (&k == top && k.type == schema::Type::Map)) continue;
            std::vector<std::string> allowed;
            for (const std::string& a : allowedOf(k)) allowed.push_back(markdownCode(a));
            out += fmt::format("| {} | {} | {} | {} | {} | {} |\n", markdownCode(k.path),
                               shortTypeName(k.type), markdownCell(k.unit),
                               k.required ? "required" : markdownCode(defaultOf(k)),
                               fmt::join(allowed, ", "), markdownCell(k.help));
        }
    }
    return out;
}

}  // namespace capillary
