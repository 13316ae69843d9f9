// The schema walk: every map, list and value of the tree checked against the declared
// schema (scene_schema.cpp), defaults filled in, and where each value sits recorded for
// messages (scene_loader.h).
#include "capillary/core/scene_loader.h"

namespace capillary::scene_loader {
namespace {

bool hasRequiredChild(const std::string& path) {
    for (const Key* k : schema::children(path))
        if (k->required) return true;
    return false;
}

}  // namespace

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
            if (!e.IsMap())
                fail(c, "expected " + element->help + " (a map), found " + schema::describe(e));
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

}  // namespace capillary::scene_loader
