#pragma once
/// The parts of a procedure besides its mountings and excitation, read with the YAML
/// procedure's rules: what a Lua procedure's procedure{...} and limits{...} are checked with, so
/// both kinds of procedure accept and refuse the same things in the same words.
#include <filesystem>
#include <string>

#include "triaxcal/yaml_check.hpp"
#include "procedure/model.hpp"
#include "registry/registry.hpp"

namespace triaxcal::procedure {

/// A file named relative to `base_dir` (lexically normalised); reported when it does not exist.
/// "" when it cannot be read.
std::string read_relative_file(yaml_check::checker& c, const yaml_check::field& f,
                               const std::filesystem::path& base_dir);

/// `method` (required) and `method_parameters` of map `m`, checked against the method's
/// manifest; `method` is set to its manifest (nullptr when unknown).
void read_method(yaml_check::checker& c, const yaml_check::map_view& m,
                 const registry::plugin_registry& plugins, procedure& p,
                 const registry::manifest*& method);

/// `reports` of map `m` (ids or {format, settings}); json is added when not named.
void read_reports(yaml_check::checker& c, const yaml_check::map_view& m,
                  const registry::plugin_registry& plugins, procedure& p);

/// A `limits` map: main_tolerance_percent, transverse_max_percent, offset_max (each > 0), decision_rule
/// (simple | guarded) and guard_factor (≥ 0, guarded only; 1 when not given).
void read_limits(yaml_check::checker& c, const yaml_check::field& f, limits_spec& l);

/// An `uncertainty` map: monte_carlo (boolean).
void read_uncertainty(yaml_check::checker& c, const yaml_check::field& f, uncertainty_spec& u);

}  // namespace triaxcal::procedure
