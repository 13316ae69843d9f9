// capillary/core/scene_schema.h — private: the one declared schema of a scene file.
//
//   const schema::Key* k = schema::find("fluid.bodies[].sphere.radius");
//   double r;
//   std::string problem = schema::checkNumber(*k, node, &r);   // "" when fine
//
// Every key is declared once (scene_schema.cpp) with its type, SI unit, default (as YAML
// text), allowed range and one line of help. Paths are dotted; the elements of a list
// are written `list[]`, so a body's sphere radius is "fluid.bodies[].sphere.radius".
// The direct children of a list element are its shape keys (exactly one per element).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace capillary::schema {

enum class Type { Number, Integer, String, Enum, Vec3, List, Map };

// An interval of allowed values; bounds are ±infinity when unbounded.
struct Range {
    double lo, hi;
    bool loOpen = false, hiOpen = false;
    bool contains(double v) const;
    std::string str() const;  // "(0, 10]", "[1, inf)", "any"
};

struct Key {
    std::string path;  // "solver.cfl", "colliders[].sphere.radius"
    Type type;
    std::string unit;                  // SI unit, "" for dimensionless or structural keys
    bool required;                     // no default: the scene must give it
    std::string def;                   // default as YAML text ("" for maps and lists)
    Range range;                       // numbers, integers (and vec3 components)
    std::vector<std::string> choices;  // enum values
    std::string help;

    std::string name() const;  // last path segment: "radius"
};

const std::vector<Key>& keys();
const Key* find(const std::string& path);
// Direct children of `path` in declaration order ("" gives the top-level keys;
// "fluid.bodies[]" gives the shape keys of a body).
std::vector<const Key*> children(const std::string& path);

const char* typeName(Type t);
// How a YAML node looks, for "found ..." in messages: "null", "'abc'", "a map", ...
std::string describe(const YAML::Node& node);

// Checks a scalar node against a Number, Integer, String or Enum key (type and range).
// Returns "" and stores the value, or returns what was expected vs what was found.
std::string checkNumber(const Key& key, const YAML::Node& node, double* value);
std::string checkInteger(const Key& key, const YAML::Node& node, long long* value);
std::string checkString(const Key& key, const YAML::Node& node);

// The candidate closest to `word` if it is a plausible typo of it, else "".
std::string closest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace capillary::schema
