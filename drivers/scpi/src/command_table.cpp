#include "triaxcal/scpi/command_table.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>

#include "triaxcal/error.hpp"

namespace triaxcal::scpi {

std::string format_number(double value) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, value);
    return std::string(buf, r.ptr);
}

std::vector<std::string> command_table::expand(const std::string& name,
                                               const std::map<std::string, double>& values) const {
    const auto it = commands.find(name);
    if (it == commands.end())
        throw error(file + ": the command table has no command \"" + name + "\"");
    std::vector<std::string> out;
    for (const std::string& line : it->second) {
        std::string s;
        std::size_t pos = 0;
        while (true) {
            const std::size_t open = line.find('{', pos);
            if (open == std::string::npos) {
                s += line.substr(pos);
                break;
            }
            const std::size_t close = line.find('}', open);
            if (close == std::string::npos)
                throw error(file + ": command " + name + ": unclosed '{' in \"" + line + "\"");
            const std::string key = line.substr(open + 1, close - open - 1);
            const auto v = values.find(key);
            if (v == values.end())
                throw error(file + ": command " + name + ": no value for {" + key + "}");
            s += line.substr(pos, open - pos) + format_number(v->second);
            pos = close + 1;
        }
        out.push_back(std::move(s));
    }
    return out;
}

std::string command_table::property(const std::string& name, const std::string& fallback) const {
    const auto it = properties.find(name);
    return it == properties.end() ? fallback : it->second;
}

command_table load_command_table(const std::string& file,
                                 std::initializer_list<std::string> required) {
    std::vector<diagnostic> found;
    auto fail = [&](const YAML::Node& n, const std::string& path, const std::string& message) {
        source_location at{file, 0, 0};
        if (n.IsDefined()) {
            at.line = n.Mark().line + 1;
            at.column = n.Mark().column + 1;
        }
        found.push_back({at, path, message});
    };
    YAML::Node root;
    try {
        root = YAML::LoadFile(file);
    } catch (const YAML::Exception& e) {
        throw validation_error({{{file, e.mark.line + 1, e.mark.column + 1}, "", e.msg}});
    }
    if (!root.IsMap()) throw validation_error({{{file, 1, 1}, "", "expected a map"}});
    command_table t;
    t.file = file;
    for (const auto& kv : root) {
        const auto key = kv.first.as<std::string>();
        if (key != "format" && key != "model" && key != "commands" && key != "properties")
            fail(kv.first, key, "unknown key (expected format, model, commands, properties)");
    }
    if (root["format"].as<std::string>("") != "triaxcal-scpi-commands/1")
        fail(root["format"].IsDefined() ? root["format"] : root, "format",
             "expected triaxcal-scpi-commands/1");
    t.model = root["model"].as<std::string>("");
    const YAML::Node commands = root["commands"];
    if (!commands.IsMap()) {
        fail(commands.IsDefined() ? commands : root, "commands", "expected a map of commands");
    } else {
        for (const auto& kv : commands) {
            const auto name = kv.first.as<std::string>();
            std::vector<std::string> lines;
            if (kv.second.IsScalar()) {
                lines.push_back(kv.second.as<std::string>());
            } else if (kv.second.IsSequence()) {
                for (const auto& l : kv.second) {
                    if (!l.IsScalar())
                        fail(l, "commands." + name, "expected a command line");
                    else
                        lines.push_back(l.as<std::string>());
                }
            } else {
                fail(kv.second, "commands." + name, "expected a line or a list of lines");
            }
            t.commands[name] = std::move(lines);
        }
        for (const auto& name : required)
            if (!commands[name]) fail(commands, "commands." + name, "required command missing");
    }
    if (const YAML::Node props = root["properties"]) {
        if (!props.IsMap()) {
            fail(props, "properties", "expected a map of scalars");
        } else {
            for (const auto& kv : props) {
                if (!kv.second.IsScalar())
                    fail(kv.second, "properties." + kv.first.as<std::string>(),
                         "expected a scalar");
                else
                    t.properties[kv.first.as<std::string>()] = kv.second.as<std::string>();
            }
        }
    }
    if (!found.empty()) throw validation_error(std::move(found));
    return t;
}

}  // namespace triaxcal::scpi
