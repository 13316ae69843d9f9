// --set overrides: "key.path=value" checked against the schema and patched into the
// parsed tree before the schema walk (scene_loader.h).
#include "capillary/core/scene_loader.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace capillary::scene_loader {
namespace {

bool isIndex(const std::string& s) {
    return !s.empty() && s.size() < 10 &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

}  // namespace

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

}  // namespace capillary::scene_loader
