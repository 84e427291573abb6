#pragma once
/// A SCPI instrument's commands as data (a YAML file per model, docs/drivers.md "Command
/// tables"): named commands, each one or more lines with `{placeholders}`, and named
/// properties (units, formats). An instrument plugin knows what "frequency" or "output_on"
/// does; the table says how one model spells it, so another model is a new file, not new code.
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "triaxcal/abi.hpp"

namespace triaxcal::scpi {

struct command_table {
    std::string file;   ///< where it was read from, for messages
    std::string model;  ///< the instrument it describes
    /// Each command's lines, e.g. "frequency" → {"FREQ {frequency_hz}"}.
    std::map<std::string, std::vector<std::string>> commands;
    /// Other scalar keys of the file's `properties` (e.g. amplitude_unit: vpp).
    std::map<std::string, std::string> properties;

    bool has(const std::string& name) const { return commands.count(name) != 0; }
    /// The lines of `name` with each `{key}` replaced by its value from `values` (numbers in
    /// the shortest form that reads back exactly); throws triaxcal::error naming the file for
    /// an unknown command or a placeholder without a value.
    TRIAXCAL_API std::vector<std::string> expand(
        const std::string& name, const std::map<std::string, double>& values = {}) const;
    /// The property `name`, or `fallback`.
    TRIAXCAL_API std::string property(const std::string& name, const std::string& fallback) const;
};

/// Reads a table (format `triaxcal-scpi-commands/1`); every problem is reported in one pass as
/// a validation_error. `required` names commands the caller needs.
TRIAXCAL_API command_table load_command_table(const std::string& file,
                                              std::initializer_list<std::string> required = {});

/// `value` in the shortest decimal form that reads back to the same double ("0.5", "1e-06").
TRIAXCAL_API std::string format_number(double value);

}  // namespace triaxcal::scpi
