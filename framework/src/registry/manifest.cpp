// plugin.yaml (format triaxcal-plugin/1): parsed and checked in one pass, every problem reported
// as file:line:col so a plugin author can fix them all at once (DESIGN.md principle 8).
#include "registry/manifest.hpp"

#include <yaml-cpp/yaml.h>

#include "input/yaml_check.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string_view>

namespace triaxcal::registry {

std::filesystem::path manifest::library_path() const {
    return file.parent_path() / ("lib" + library + ".so");
}

namespace {

constexpr std::string_view manifest_format = "triaxcal-plugin/1";

/// Collects diagnostics for one file; yaml-cpp marks are 0-based, ours 1-based.
struct reader {
    std::string file;
    std::vector<diagnostic> diags;

    source_location at(const YAML::Node& n) const {
        const YAML::Mark m = n.Mark();
        if (m.line < 0) return {file, 0, 0};
        return {file, m.line + 1, m.column + 1};
    }
    void fail(const YAML::Node& n, const std::string& path, const std::string& message) {
        diags.push_back({at(n), path, message});
    }
};

std::string join_path(const std::string& prefix, const std::string& key) {
    return prefix.empty() ? key : prefix + "." + key;
}

/// How a node looks, for "expected …, got …" messages.
std::string describe(const YAML::Node& n) {
    if (!n.IsDefined() || n.IsNull()) return "nothing";
    if (n.IsSequence()) return "a sequence";
    if (n.IsMap()) return "a map";
    return "\"" + n.Scalar() + "\"";
}


/// Report every key of `map` not in `allowed`, suggesting the nearest allowed key.
void check_keys(reader& r, const YAML::Node& map, std::initializer_list<std::string_view> allowed,
                const std::string& path) {
    std::vector<std::string> seen;
    for (const auto& kv : map) {
        const std::string key = kv.first.Scalar();
        if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
            r.fail(kv.first, join_path(path, key), "key given twice");
            continue;
        }
        seen.push_back(key);
        if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
        r.fail(kv.first, join_path(path, key),
               "unknown key '" + key + "'" +
                   yaml_check::did_you_mean(key, std::vector<std::string>(allowed.begin(), allowed.end())));
    }
}

std::optional<std::string> read_string(reader& r, const YAML::Node& n, const std::string& path) {
    if (!n.IsScalar()) {
        r.fail(n, path, "expected a string, got " + describe(n));
        return std::nullopt;
    }
    return n.Scalar();
}

std::optional<double> read_number(reader& r, const YAML::Node& n, const std::string& path) {
    double v = 0;
    // .nan would make every range comparison false; .inf stays (an unbounded limit).
    if (n.IsScalar() && YAML::convert<double>::decode(n, v) && !std::isnan(v)) return v;
    r.fail(n, path, "expected a number, got " + describe(n));
    return std::nullopt;
}

std::optional<long long> read_integer(reader& r, const YAML::Node& n, const std::string& path) {
    long long v = 0;
    if (n.IsScalar() && YAML::convert<long long>::decode(n, v)) return v;
    r.fail(n, path, "expected an integer, got " + describe(n));
    return std::nullopt;
}

std::optional<bool> read_boolean(reader& r, const YAML::Node& n, const std::string& path) {
    bool v = false;
    if (n.IsScalar() && YAML::convert<bool>::decode(n, v)) return v;
    r.fail(n, path, "expected true or false, got " + describe(n));
    return std::nullopt;
}

/// A required non-empty string at key `key` of `root`.
std::string required_string(reader& r, const YAML::Node& root, const char* key) {
    const YAML::Node n = root[key];
    if (!n) {
        r.fail(root, key, "required key is missing");
        return {};
    }
    const auto s = read_string(r, n, key);
    if (s && s->empty()) r.fail(n, key, "must not be empty");
    return s.value_or("");
}

bool is_plugin_id(const std::string& id) {
    if (id.empty() || !std::isalnum(static_cast<unsigned char>(id.front()))) return false;
    return std::all_of(id.begin(), id.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
    });
}

/// "major.minor" with both parts unsigned decimal integers.
bool parse_abi(const std::string& s, std::uint32_t& major, std::uint32_t& minor) {
    const auto dot = s.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == s.size()) return false;
    const auto digits = [](std::string_view part) {
        return part.size() <= 9 && std::all_of(part.begin(), part.end(), [](char c) {
                   return std::isdigit(static_cast<unsigned char>(c));
               });
    };
    const std::string_view a(s.data(), dot), b(s.data() + dot + 1, s.size() - dot - 1);
    if (!digits(a) || !digits(b)) return false;
    major = static_cast<std::uint32_t>(std::stoul(std::string(a)));
    minor = static_cast<std::uint32_t>(std::stoul(std::string(b)));
    return true;
}

void parse_roles(reader& r, const YAML::Node& n, manifest& m) {
    static constexpr std::string_view known[] = {"exciter", "reference", "daq", "dut",
                                                 "positioner", "environment"};
    if (!n.IsSequence() || n.size() == 0) {
        r.fail(n, "roles", "expected a non-empty sequence of roles, got " + describe(n));
        return;
    }
    for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string path = "roles[" + std::to_string(i) + "]";
        const auto role = read_string(r, n[i], path);
        if (!role) continue;
        if (std::find(std::begin(known), std::end(known), *role) == std::end(known)) {
            r.fail(n[i], path,
                   "unknown role \"" + *role +
                       "\" (expected exciter, reference, daq, dut or positioner)");
        } else if (std::find(m.roles.begin(), m.roles.end(), *role) != m.roles.end()) {
            r.fail(n[i], path, "role \"" + *role + "\" is listed twice");
        } else {
            m.roles.push_back(*role);
        }
    }
}

void parse_mountings(reader& r, const YAML::Node& n, mounting_requirements& req) {
    if (!n.IsMap()) {
        r.fail(n, "mountings", "expected a map, got " + describe(n));
        return;
    }
    check_keys(r, n,
               {"min", "max", "motion_rank", "max_condition", "axis_aligned", "all_axes_excited"},
               "mountings");
    const auto count = [&](const char* key, int lowest) -> std::optional<int> {
        const YAML::Node v = n[key];
        if (!v) return std::nullopt;
        const std::string path = std::string("mountings.") + key;
        const auto i = read_integer(r, v, path);
        if (!i) return std::nullopt;
        if (*i < lowest || *i > 1000000) {
            r.fail(v, path, "expected an integer >= " + std::to_string(lowest) + ", got " +
                                std::to_string(*i));
            return std::nullopt;
        }
        return static_cast<int>(*i);
    };
    if (const auto v = count("min", 0)) req.min_count = *v;
    if (const auto v = count("max", 1)) {
        req.max_count = *v;
        if (req.max_count < req.min_count)
            r.fail(n["max"], "mountings.max", "is less than mountings.min");
    }
    if (const YAML::Node v = n["motion_rank"]) {
        if (const auto rank = read_integer(r, v, "mountings.motion_rank")) {
            if (*rank < 0 || *rank > 3)
                r.fail(v, "mountings.motion_rank", "expected 0, 1, 2 or 3, got " + v.Scalar());
            else
                req.motion_rank = static_cast<int>(*rank);
        }
    }
    if (const YAML::Node v = n["max_condition"]) {
        if (const auto c = read_number(r, v, "mountings.max_condition")) {
            if (!(*c >= 1))  // a condition number is never below 1 (and NaN is refused)
                r.fail(v, "mountings.max_condition", "expected a number >= 1, got " + v.Scalar());
            else
                req.max_condition = *c;
        }
    }
    if (const YAML::Node v = n["axis_aligned"])
        req.axis_aligned = read_boolean(r, v, "mountings.axis_aligned").value_or(false);
    if (const YAML::Node v = n["all_axes_excited"])
        req.all_axes_excited = read_boolean(r, v, "mountings.all_axes_excited").value_or(false);
}

std::optional<parameter_type> parse_type(const std::string& s) {
    if (s == "number") return parameter_type::number;
    if (s == "integer") return parameter_type::integer;
    if (s == "boolean") return parameter_type::boolean;
    if (s == "string") return parameter_type::string;
    if (s == "vector") return parameter_type::vector;
    return std::nullopt;
}

std::string range_text(const parameter_spec& p) {
    std::ostringstream out;
    out.precision(17);
    if (p.min && p.max) out << "in [" << *p.min << ", " << *p.max << "]";
    else if (p.min) out << ">= " << *p.min;
    else out << "<= " << *p.max;
    return out.str();
}

/// A numeric value (a default or one of its elements) against the spec's range.
bool in_range(reader& r, const YAML::Node& n, const std::string& path, const parameter_spec& p,
              double v) {
    if ((p.min && v < *p.min) || (p.max && v > *p.max)) {
        r.fail(n, path, "default " + n.Scalar() + " is out of range (expected " + range_text(p) + ")");
        return false;
    }
    return true;
}

std::optional<parameter_value> parse_default(reader& r, const YAML::Node& n,
                                             const std::string& path, const parameter_spec& p) {
    switch (p.type) {
        case parameter_type::number: {
            const auto v = read_number(r, n, path);
            if (v && in_range(r, n, path, p, *v)) return *v;
            return std::nullopt;
        }
        case parameter_type::integer: {
            const auto v = read_integer(r, n, path);
            if (v && in_range(r, n, path, p, static_cast<double>(*v)))
                return static_cast<double>(*v);
            return std::nullopt;
        }
        case parameter_type::boolean: {
            const auto v = read_boolean(r, n, path);
            if (v) return *v;
            return std::nullopt;
        }
        case parameter_type::string: {
            const auto v = read_string(r, n, path);
            if (!v) return std::nullopt;
            if (!p.choices.empty() &&
                std::find(p.choices.begin(), p.choices.end(), *v) == p.choices.end()) {
                r.fail(n, path, "default \"" + *v + "\" is not one of the choices");
                return std::nullopt;
            }
            return *v;
        }
        case parameter_type::vector: {
            if (!n.IsSequence()) {
                r.fail(n, path, "expected a sequence of numbers, got " + describe(n));
                return std::nullopt;
            }
            std::vector<double> values;
            bool ok = true;
            for (std::size_t i = 0; i < n.size(); ++i) {
                const std::string element = path + "[" + std::to_string(i) + "]";
                const auto v = read_number(r, n[i], element);
                ok = v && in_range(r, n[i], element, p, *v) && ok;
                if (v) values.push_back(*v);
            }
            if (p.length && n.size() != *p.length) {
                r.fail(n, path, "default has " + std::to_string(n.size()) +
                                    " elements, length is " + std::to_string(*p.length));
                ok = false;
            }
            if (ok) return values;
            return std::nullopt;
        }
    }
    return std::nullopt;
}

parameter_spec parse_parameter(reader& r, const std::string& name, const YAML::Node& n) {
    const std::string path = "parameters." + name;
    parameter_spec p;
    p.name = name;
    if (!n.IsMap()) {
        r.fail(n, path, "expected a map with at least `type`, got " + describe(n));
        return p;
    }
    check_keys(r, n, {"type", "unit", "description", "min", "max", "choices", "length", "default"},
               path);
    const YAML::Node type = n["type"];
    bool type_known = false;
    if (!type) {
        r.fail(n, path + ".type", "required key is missing");
    } else if (const auto s = read_string(r, type, path + ".type")) {
        if (const auto t = parse_type(*s)) {
            p.type = *t, type_known = true;
        } else {
            r.fail(type, path + ".type",
                   "unknown type \"" + *s + "\" (expected number, integer, boolean, string or vector)");
        }
    }
    if (const YAML::Node v = n["unit"]) p.unit = read_string(r, v, path + ".unit").value_or("");
    if (const YAML::Node v = n["description"])
        p.description = read_string(r, v, path + ".description").value_or("");

    const bool numeric = p.type == parameter_type::number || p.type == parameter_type::integer ||
                         p.type == parameter_type::vector;
    for (const char* bound : {"min", "max"}) {
        const YAML::Node v = n[bound];
        if (!v) continue;
        const std::string bound_path = path + "." + bound;
        if (type_known && !numeric) {
            r.fail(v, bound_path, "only number, integer and vector parameters have a range");
            continue;
        }
        const auto x = read_number(r, v, bound_path);
        if (x) (std::string_view(bound) == "min" ? p.min : p.max) = *x;
    }
    if (p.min && p.max && *p.min > *p.max) r.fail(n["max"], path + ".max", "is less than min");

    if (const YAML::Node v = n["choices"]) {
        if (type_known && p.type != parameter_type::string) {
            r.fail(v, path + ".choices", "only string parameters have choices");
        } else if (!v.IsSequence() || v.size() == 0) {
            r.fail(v, path + ".choices", "expected a non-empty sequence, got " + describe(v));
        } else {
            for (std::size_t i = 0; i < v.size(); ++i) {
                const auto c = read_string(r, v[i], path + ".choices[" + std::to_string(i) + "]");
                if (c) p.choices.push_back(*c);
            }
        }
    }
    if (const YAML::Node v = n["length"]) {
        if (type_known && p.type != parameter_type::vector) {
            r.fail(v, path + ".length", "only vector parameters have a length");
        } else if (const auto len = read_integer(r, v, path + ".length")) {
            if (*len < 1)
                r.fail(v, path + ".length", "expected a positive integer, got " + v.Scalar());
            else
                p.length = static_cast<std::size_t>(*len);
        }
    }
    if (const YAML::Node v = n["default"]; v && type_known)
        p.default_value = parse_default(r, v, path + ".default", p);
    return p;
}

void parse_parameters(reader& r, const YAML::Node& n, manifest& m) {
    if (n.IsNull()) return;  // `parameters:` with nothing under it: no parameters
    if (!n.IsMap()) {
        r.fail(n, "parameters", "expected a map of parameter name to spec, got " + describe(n));
        return;
    }
    for (const auto& kv : n) {
        const std::string name = kv.first.Scalar();
        if (!kv.first.IsScalar() || name.empty()) {
            r.fail(kv.first, "parameters", "a parameter name must be a non-empty string");
            continue;
        }
        const auto same = [&](const parameter_spec& p) { return p.name == name; };
        if (std::any_of(m.parameters.begin(), m.parameters.end(), same)) {
            r.fail(kv.first, "parameters." + name, "parameter declared twice");
            continue;
        }
        m.parameters.push_back(parse_parameter(r, name, kv.second));
    }
}

void parse_root(reader& r, const YAML::Node& root, manifest& m) {
    check_keys(r, root,
               {"format", "id", "kind", "version", "abi", "library", "description", "roles",
                "mountings", "parameters"},
               "");

    if (const YAML::Node f = root["format"]; !f) {
        r.fail(root, "format", "required key is missing (expected triaxcal-plugin/1)");
    } else if (const auto s = read_string(r, f, "format"); s && *s != manifest_format) {
        r.fail(f, "format", "unsupported format \"" + *s + "\" (expected triaxcal-plugin/1)");
    }

    m.id = required_string(r, root, "id");
    if (!m.id.empty() && !is_plugin_id(m.id))
        r.fail(root["id"], "id", "\"" + m.id + "\" is not a plugin id (letters, digits, - _ .)");
    m.kind = required_string(r, root, "kind");
    const bool kind_known = m.kind == "method" || m.kind == "instrument" || m.kind == "report";
    if (!m.kind.empty() && !kind_known)
        r.fail(root["kind"], "kind",
               "unknown kind \"" + m.kind + "\" (expected method, instrument or report)");
    m.version = required_string(r, root, "version");

    const std::string abi = required_string(r, root, "abi");
    if (!abi.empty() && !parse_abi(abi, m.abi_major, m.abi_minor))
        r.fail(root["abi"], "abi", "expected \"major.minor\" (e.g. \"1.0\"), got \"" + abi + "\"");

    m.library = required_string(r, root, "library");
    if (m.library.find('/') != std::string::npos)
        r.fail(root["library"], "library",
               "is a base name (lib<library>.so beside plugin.yaml), not a path");
    if (const YAML::Node d = root["description"])
        m.description = read_string(r, d, "description").value_or("");

    // Roles mean something only for instruments, but are checked wherever they appear (the
    // format's own example puts them on a method).
    if (const YAML::Node roles = root["roles"]) {
        parse_roles(r, roles, m);
    } else if (m.kind == "instrument") {
        r.fail(root, "roles", "required key is missing (the bench roles this instrument can fill)");
    }
    if (const YAML::Node mountings = root["mountings"]) {
        if (kind_known && m.kind != "method")
            r.fail(mountings, "mountings", "only method plugins state mounting requirements");
        else
            parse_mountings(r, mountings, m.mountings);
    }
    if (const YAML::Node parameters = root["parameters"]) parse_parameters(r, parameters, m);
}

}  // namespace

manifest parse_manifest(const std::filesystem::path& file) {
    reader r{file.string(), {}};
    manifest m;
    m.file = file;
    YAML::Node root;
    try {
        std::ifstream in(file);
        if (!in) throw validation_error({{{r.file, 0, 0}, "", "cannot open the plugin manifest"}});
        root = YAML::Load(in);
    } catch (const YAML::Exception& e) {
        throw validation_error({{{r.file, e.mark.line + 1, e.mark.column + 1}, "", e.msg}});
    }
    if (!root.IsMap()) {
        throw validation_error(
            {{r.at(root), "", "expected a map (a triaxcal-plugin/1 manifest), got " + describe(root)}});
    }
    parse_root(r, root, m);
    if (!r.diags.empty()) throw validation_error(std::move(r.diags));
    return m;
}

}  // namespace triaxcal::registry
