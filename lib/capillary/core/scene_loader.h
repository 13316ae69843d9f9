// capillary/core/scene_loader.h — private: the Loader that reads a scene file in four
// jobs, one file each: --set patching (scene_overrides.cpp), the walk of the tree against
// the declared schema (scene_resolve.cpp), the typed read into Scene (scene_read.cpp) and
// the checks across keys (scene_checks.cpp); scene.cpp runs them in that order.
#pragma once

#include "capillary/core/error.h"
#include "capillary/core/scene.h"
#include "capillary/core/scene_schema.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace capillary::scene_loader {

using schema::Key;
using schema::Type;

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

inline int lineOf(const YAML::Node& node, int fallback) {
    if (!node.IsDefined() || node.Mark().is_null()) return fallback;
    return node.Mark().line + 1;
}

inline std::string join(const std::string& parent, const std::string& name) {
    return parent.empty() ? name : parent + "." + name;
}

// "unknown key ..." with the closest sibling, or where that name is a key, or the choices.
std::string unknownKey(const std::string& pattern, const std::string& parentPath,
                       const std::string& name);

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

}  // namespace capillary::scene_loader
