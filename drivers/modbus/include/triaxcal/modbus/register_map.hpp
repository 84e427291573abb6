#pragma once
/// A device's Modbus register map as data (a YAML file, docs/drivers.md "Register maps"): named
/// registers with their table, address, type and scaling, named values of enumerated registers
/// and the texts of fault codes. An instrument plugin knows what "enable" or "status" means; the
/// map says where they are on one controller, so another controller is a new file, not new code.
#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "triaxcal/modbus/client.hpp"
#include "triaxcal/modbus/options.hpp"

namespace triaxcal::modbus {

/// How a register holds its value. 32-bit types span two registers in the map's word order;
/// `ascii` spans `words` registers, two characters each, high byte first.
enum class value_type { u16, i16, u32, i32, f32, ascii };

struct register_spec {
    std::string name;
    register_table table = register_table::holding;
    int address = 0;  ///< 0-based protocol address
    value_type type = value_type::u16;
    double scale = 1;  ///< raw register value = physical value × scale (e.g. 1000 for mHz)
    int words = 1;     ///< registers spanned (derived from the type; ascii: given)
};

struct TRIAXCAL_API register_map {
    std::string file;   ///< where it was read from, for messages
    std::string model;  ///< the device it describes
    word_order words = word_order::big;
    std::map<std::string, register_spec> registers;
    /// Named raw values of enumerated registers: values["status"]["at_level"] = 2.
    std::map<std::string, std::map<std::string, double>> values;
    std::map<int, std::string> fault_codes;

    bool has(const std::string& name) const { return registers.count(name) != 0; }
    /// The register `name`; throws triaxcal::error naming the file if the map lacks it.
    const register_spec& at(const std::string& name) const;
    /// The raw value `values[group][name]`; throws triaxcal::error naming the file if absent.
    double value(const std::string& group, const std::string& name) const;
    /// "fault 2 (amplifier overcurrent)", or "fault 7 (not in the register map)".
    std::string fault_text(int code) const;
};

/// Reads and checks a map file (format `triaxcal-register-map/1`); every problem of the file is
/// reported in one pass as a validation_error (`file:line:col: path: message`). `required`
/// names registers the caller needs.
TRIAXCAL_API register_map load_register_map(const std::string& file,
                                            std::initializer_list<std::string> required = {});

/// The physical value of `r` (raw / scale), read with one request.
TRIAXCAL_API double read_value(client& c, const register_map& m, const register_spec& r);
/// The text of an ascii register (trailing NULs and spaces dropped).
TRIAXCAL_API std::string read_text(client& c, const register_spec& r);
/// How a value the register cannot hold exactly is rounded. `toward_zero` for a set point that
/// was checked against a limit: the device never gets more than was checked.
enum class rounding { nearest, toward_zero };

/// Writes physical `value` × scale to holding register(s) `r`, rounded as `mode` says; throws
/// triaxcal::error (before sending) if `r` is an input register or the value does not fit.
TRIAXCAL_API void write_value(client& c, const register_map& m, const register_spec& r,
                              double value, rounding mode = rounding::nearest);

/// "benchsim SC-100, serial 100231, firmware 1.03": the device's identity from the map's
/// optional registers `model` (ascii), `serial` and `firmware` (those it has).
TRIAXCAL_API std::string read_identity(client& c, const register_map& m);

/// The raw registers holding `value` (physical) in `r`, for a server or emulator laying out
/// the same map; throws triaxcal::error if it does not fit.
TRIAXCAL_API std::vector<std::uint16_t> encode_value(const register_spec& r, word_order order,
                                                     double value,
                                                     rounding mode = rounding::nearest);
/// The physical value held by `regs` (r.words registers).
TRIAXCAL_API double decode_value(const register_spec& r, word_order order,
                                 const std::vector<std::uint16_t>& regs);

}  // namespace triaxcal::modbus
