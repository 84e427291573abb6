#include "triaxcal/modbus/register_map.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "triaxcal/modbus/words.hpp"

namespace triaxcal::modbus {

namespace {

/// Collects the diagnostics of one file, each at its node's place.
struct checker {
    std::string file;
    std::vector<diagnostic> found;
    void fail(const YAML::Node& n, const std::string& path, const std::string& message) {
        source_location at{file, 0, 0};
        if (n.IsDefined()) {
            at.line = n.Mark().line + 1;
            at.column = n.Mark().column + 1;
        }
        found.push_back({at, path, message});
    }
};

int words_of(value_type t) {
    return t == value_type::u32 || t == value_type::i32 || t == value_type::f32 ? 2 : 1;
}

void parse_register(checker& c, const std::string& name, const YAML::Node& n, register_map& m) {
    const std::string path = "registers." + name;
    if (!n.IsMap()) return c.fail(n, path, "expected a map {table, address, type[, scale, words]}");
    register_spec r;
    r.name = name;
    for (const auto& kv : n) {
        const auto key = kv.first.as<std::string>();
        if (key != "table" && key != "address" && key != "type" && key != "scale" && key != "words")
            c.fail(kv.first, path + "." + key,
                   "unknown key (expected table, address, type, scale, words)");
    }
    const std::string table = n["table"] ? n["table"].as<std::string>("") : "holding";
    if (table == "holding") {
        r.table = register_table::holding;
    } else if (table == "input") {
        r.table = register_table::input;
    } else {
        c.fail(n["table"], path + ".table", "expected holding or input, got \"" + table + "\"");
    }
    try {
        r.address = n["address"].as<int>();
    } catch (const YAML::Exception&) {
        return c.fail(n["address"].IsDefined() ? n["address"] : n, path + ".address",
                      "expected an integer address in [0, 65535]");
    }
    const std::string type = n["type"] ? n["type"].as<std::string>("") : "";
    static const std::map<std::string, value_type> types{
        {"u16", value_type::u16}, {"i16", value_type::i16}, {"u32", value_type::u32},
        {"i32", value_type::i32}, {"f32", value_type::f32}, {"ascii", value_type::ascii}};
    const auto t = types.find(type);
    if (t == types.end())
        return c.fail(n["type"].IsDefined() ? n["type"] : n, path + ".type",
                      "expected u16, i16, u32, i32, f32 or ascii, got \"" + type + "\"");
    r.type = t->second;
    r.words = words_of(r.type);
    if (r.type == value_type::ascii) {
        r.words = n["words"] ? n["words"].as<int>(0) : 0;
        if (r.words < 1 || r.words > 64)
            c.fail(n["words"].IsDefined() ? n["words"] : n, path + ".words",
                   "an ascii register needs words in [1, 64]");
    } else if (n["words"]) {
        c.fail(n["words"], path + ".words", "only an ascii register takes words");
    }
    if (n["scale"]) {
        r.scale = n["scale"].as<double>(0);
        if (!(r.scale > 0) || !std::isfinite(r.scale))
            c.fail(n["scale"], path + ".scale", "expected a positive number");
    }
    if (r.address < 0 || r.address + r.words > 65536)
        c.fail(n["address"], path + ".address", "the register(s) must lie in [0, 65535]");
    m.registers[name] = r;
}

}  // namespace

const register_spec& register_map::at(const std::string& name) const {
    const auto it = registers.find(name);
    if (it == registers.end())
        throw error(file + ": the register map has no register \"" + name + "\"");
    return it->second;
}

double register_map::value(const std::string& group, const std::string& name) const {
    const auto g = values.find(group);
    if (g != values.end()) {
        const auto v = g->second.find(name);
        if (v != g->second.end()) return v->second;
    }
    throw error(file + ": the register map has no value values." + group + "." + name);
}

std::string register_map::fault_text(int code) const {
    const auto it = fault_codes.find(code);
    return "fault " + std::to_string(code) + " (" +
           (it == fault_codes.end() ? std::string("not in the register map") : it->second) + ")";
}

register_map load_register_map(const std::string& file,
                               std::initializer_list<std::string> required) {
    checker c{file, {}};
    register_map m;
    m.file = file;
    YAML::Node root;
    try {
        root = YAML::LoadFile(file);
    } catch (const YAML::Exception& e) {
        throw validation_error({{{file, e.mark.line + 1, e.mark.column + 1}, "", e.msg}});
    }
    if (!root.IsMap()) throw validation_error({{{file, 1, 1}, "", "expected a map"}});
    for (const auto& kv : root) {
        const auto key = kv.first.as<std::string>();
        if (key != "format" && key != "model" && key != "word_order" && key != "registers" &&
            key != "values" && key != "fault_codes")
            c.fail(kv.first, key,
                   "unknown key (expected format, model, word_order, registers, values, "
                   "fault_codes)");
    }
    if (root["format"].as<std::string>("") != "triaxcal-register-map/1")
        c.fail(root["format"].IsDefined() ? root["format"] : root, "format",
               "expected triaxcal-register-map/1");
    m.model = root["model"].as<std::string>("");
    const std::string order = root["word_order"].as<std::string>("big");
    if (order == "little") {
        m.words = word_order::little;
    } else if (order != "big") {
        c.fail(root["word_order"], "word_order", "expected big or little, got \"" + order + "\"");
    }
    const YAML::Node regs = root["registers"];
    if (!regs.IsMap()) {
        c.fail(regs.IsDefined() ? regs : root, "registers", "expected a map of named registers");
    } else {
        for (const auto& kv : regs) parse_register(c, kv.first.as<std::string>(), kv.second, m);
    }
    for (const auto& name : required)
        if (regs.IsMap() && !regs[name])
            c.fail(regs, "registers." + name, "required register missing");
    if (const YAML::Node values = root["values"]) {
        for (const auto& group : values) {
            const auto g = group.first.as<std::string>();
            if (!group.second.IsMap()) {
                c.fail(group.second, "values." + g, "expected a map name: raw value");
                continue;
            }
            for (const auto& kv : group.second) {
                try {
                    m.values[g][kv.first.as<std::string>()] = kv.second.as<double>();
                } catch (const YAML::Exception&) {
                    c.fail(kv.second, "values." + g + "." + kv.first.as<std::string>(),
                           "expected a number");
                }
            }
        }
    }
    if (const YAML::Node faults = root["fault_codes"]) {
        for (const auto& kv : faults) {
            try {
                m.fault_codes[kv.first.as<int>()] = kv.second.as<std::string>();
            } catch (const YAML::Exception&) {
                c.fail(kv.first, "fault_codes", "expected integer code: text");
            }
        }
    }
    if (!c.found.empty()) throw validation_error(std::move(c.found));
    return m;
}

std::vector<std::uint16_t> encode_value(const register_spec& r, word_order order, double value,
                                        rounding mode) {
    const double raw = value * r.scale;
    auto refuse = [&](const char* range) {
        throw error("register " + r.name + ": " + std::to_string(value) + " (raw " +
                    std::to_string(raw) + ") does not fit " + range);
    };
    if (!std::isfinite(raw)) refuse("a register");
    const double n = mode == rounding::toward_zero ? std::trunc(raw) : std::round(raw);
    switch (r.type) {
        case value_type::u16:
            if (n < 0 || n > 65535) refuse("u16");
            return {static_cast<std::uint16_t>(n)};
        case value_type::i16:
            if (n < -32768 || n > 32767) refuse("i16");
            return {static_cast<std::uint16_t>(static_cast<std::int16_t>(n))};
        case value_type::u32: {
            if (n < 0 || n > 4294967295.0) refuse("u32");
            const auto p = to_registers(static_cast<std::uint32_t>(n), order);
            return {p[0], p[1]};
        }
        case value_type::i32: {
            if (n < -2147483648.0 || n > 2147483647.0) refuse("i32");
            const auto p = to_registers(static_cast<std::int32_t>(n), order);
            return {p[0], p[1]};
        }
        case value_type::f32: {
            if (std::abs(raw) > std::numeric_limits<float>::max()) refuse("f32");
            float f = static_cast<float>(raw);
            if (mode == rounding::toward_zero && std::abs(static_cast<double>(f)) > std::abs(raw))
                f = std::nextafter(f, 0.0f);
            const auto p = to_registers(f, order);
            return {p[0], p[1]};
        }
        case value_type::ascii:
            break;
    }
    throw error("register " + r.name + " holds text, not a number");
}

double decode_value(const register_spec& r, word_order order,
                    const std::vector<std::uint16_t>& regs) {
    if (regs.size() != static_cast<std::size_t>(r.words))
        throw error("register " + r.name + ": expected " + std::to_string(r.words) +
                    " registers, got " + std::to_string(regs.size()));
    double raw = 0;
    switch (r.type) {
        case value_type::u16:
            raw = regs[0];
            break;
        case value_type::i16:
            raw = static_cast<std::int16_t>(regs[0]);
            break;
        case value_type::u32:
            raw = uint32_from({regs[0], regs[1]}, order);
            break;
        case value_type::i32:
            raw = int32_from({regs[0], regs[1]}, order);
            break;
        case value_type::f32:
            raw = float_from({regs[0], regs[1]}, order);
            break;
        case value_type::ascii:
            throw error("register " + r.name + " holds text, not a number");
    }
    return raw / r.scale;
}

double read_value(client& c, const register_map& m, const register_spec& r) {
    return decode_value(r, m.words, c.read_registers(r.table, r.address, r.words));
}

std::string read_text(client& c, const register_spec& r) {
    std::string s;
    for (const std::uint16_t w : c.read_registers(r.table, r.address, r.words)) {
        s += static_cast<char>(w >> 8);
        s += static_cast<char>(w & 0xFF);
    }
    while (!s.empty() && (s.back() == '\0' || s.back() == ' ')) s.pop_back();
    return s;
}

std::string read_identity(client& c, const register_map& m) {
    std::string id = m.has("model") ? read_text(c, m.at("model")) : m.model;
    if (m.has("serial")) {
        const register_spec& r = m.at("serial");
        id += ", serial " + (r.type == value_type::ascii
                                 ? read_text(c, r)
                                 : std::to_string(std::llround(read_value(c, m, r))));
    }
    if (m.has("firmware")) {
        const register_spec& r = m.at("firmware");
        if (r.type == value_type::ascii) {
            id += ", firmware " + read_text(c, r);
        } else {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%g", read_value(c, m, r));
            id += std::string(", firmware ") + buf;
        }
    }
    return id;
}

void write_value(client& c, const register_map& m, const register_spec& r, double value,
                 rounding mode) {
    if (r.table != register_table::holding)
        throw error(m.file + ": register " + r.name +
                    " is an input register: it cannot be written");
    const auto regs = encode_value(r, m.words, value, mode);
    if (regs.size() == 1) {
        c.write_register(r.address, regs[0]);
    } else {
        c.write_registers(r.address, regs);
    }
}

}  // namespace triaxcal::modbus
