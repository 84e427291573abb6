// YAML procedures (format triaxcal-procedure/1, docs/procedure-format.md): every key, type and
// range checked, the method and report plugins resolved through their manifests, the mountings
// checked against what the method needs. All problems are collected, then thrown at once.
#include <algorithm>
#include <filesystem>
#include <system_error>

#include "procedure/excitation_reader.hpp"
#include "procedure/loader.hpp"
#include "procedure/metadata_reader.hpp"
#include "procedure/mounting_reader.hpp"
#include "procedure/plugin_lookup.hpp"
#include "triaxcal/yaml_check.hpp"

namespace triaxcal::procedure {

namespace fs = std::filesystem;
using yaml_check::checker;
using yaml_check::field;
using yaml_check::map_view;

namespace {
constexpr const char* procedure_format = "triaxcal-procedure/1";
constexpr const char* always_written_report = "json";
}  // namespace

std::string read_relative_file(checker& c, const field& f, const fs::path& base_dir) {
    const auto name = c.string(f);
    if (!name) return "";
    if (name->empty()) {
        c.report(f, "expected a file name, got an empty string");
        return "";
    }
    const fs::path resolved = (base_dir / fs::path(*name)).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec))
        c.report(f, "file not found: " + resolved.string() + " (relative to " +
                        (base_dir.empty() ? std::string(".") : base_dir.string()) + ")");
    return resolved.string();
}

void read_method(checker& c, const map_view& m, const registry::plugin_registry& plugins,
                 procedure& p, const registry::manifest*& method) {
    const auto f = m.get("method");
    if (!f) {
        c.report(c.where_key(m.self()), "method", "missing required key");
        return;
    }
    const auto id = c.string(*f);
    if (!id) return;
    p.method = *id;
    method = find_plugin(c, *f, plugins, *id, "method");
    if (!method) return;
    check_plugin_parameters(c, *method, m.get("method_parameters"), "method_parameters",
                            c.where(*f), p.method_parameters);
}

void read_reports(checker& c, const map_view& m, const registry::plugin_registry& plugins,
                  procedure& p) {
    const auto list = m.get("reports");
    for (const field& item : list ? c.elements(*list) : std::vector<field>{}) {
        report_spec r;
        r.where = c.where(item);
        field id_field = item;
        std::optional<field> settings;
        if (item.value.IsMap()) {
            map_view rm(c, item, {"format", "settings"});
            const auto format = rm.require("format");
            if (!format) continue;
            id_field = *format;
            settings = rm.get("settings");
        } else if (!item.value.IsScalar()) {
            c.report(item, "expected a report id or {format: id, settings: {...}}, got " +
                               yaml_check::describe(item.value));
            continue;
        }
        const auto id = c.string(id_field);
        if (!id) continue;
        r.format = *id;
        const registry::manifest* manifest = find_plugin(c, id_field, plugins, *id, "report");
        if (!manifest) continue;
        check_plugin_parameters(c, *manifest, settings,
                                yaml_check::child_path(item.path, "settings"), r.where, r.settings);
        p.reports.push_back(std::move(r));
    }

    const bool has_json = std::any_of(p.reports.begin(), p.reports.end(), [](const auto& r) {
        return r.format == always_written_report;
    });
    if (has_json) return;
    const registry::manifest* json = plugins.find(always_written_report, "report");
    if (!json) {
        c.report(list ? c.where_key(*list) : c.where_key(m.self()), "reports",
                 "the json report plugin, written for every run, is not installed");
        return;
    }
    report_spec r;
    r.format = always_written_report;
    r.where = list ? c.where_key(*list) : c.where_key(m.self());
    check_plugin_parameters(c, *json, std::nullopt, "reports.json.settings", r.where, r.settings);
    p.reports.push_back(std::move(r));
}

void read_limits(checker& c, const field& f, limits_spec& l) {
    map_view m(c, f,
               {"main_tolerance_percent", "transverse_max_percent", "offset_max", "decision_rule",
                "guard_factor"});
    if (const auto g = m.get("main_tolerance_percent"))
        l.main_tolerance_percent = c.number(*g, yaml_check::positive());
    if (const auto g = m.get("transverse_max_percent"))
        l.transverse_max_percent = c.number(*g, yaml_check::positive());
    if (const auto g = m.get("offset_max")) l.offset_max = c.number(*g, yaml_check::positive());
    if (const auto g = m.get("decision_rule"))
        if (const auto rule = c.choice(*g, {"simple", "guarded"}))
            l.rule = *rule == "guarded" ? decision_rule::guarded : decision_rule::simple;
    l.guard_factor = l.rule == decision_rule::guarded ? 1.0 : 0.0;
    if (const auto g = m.get("guard_factor")) {
        const auto r = c.number(*g, yaml_check::non_negative());
        if (r && l.rule != decision_rule::guarded)
            c.report(*g, "a guard factor needs decision_rule: guarded (simple acceptance has no "
                         "guard band)");
        else if (r)
            l.guard_factor = *r;
    }
}

void read_uncertainty(checker& c, const field& f, uncertainty_spec& u) {
    map_view m(c, f, {"monte_carlo"});
    if (const auto g = m.get("monte_carlo")) u.monte_carlo = c.boolean(*g).value_or(false);
}

namespace {

void read_procedure(checker& c, const YAML::Node& root, const registry::plugin_registry& plugins,
                    procedure& p, const copied_files* copies) {
    if (!yaml_check::check_format(c, root, procedure_format)) return;
    map_view m(c, field{YAML::Node(), root, ""},
               {"format", "name", "method", "method_parameters", "bench", "dut", "mountings",
                "excitation", "reports", "limits", "uncertainty"});
    if (!m.is_map()) return;

    if (const auto name = m.require("name")) {
        p.name = c.string(*name).value_or("");
        if (name->value.IsScalar() && p.name.empty()) c.report(*name, "must not be empty");
    }
    const registry::manifest* method = nullptr;
    read_method(c, m, plugins, p, method);

    const fs::path base_dir = fs::path(p.file).parent_path();
    if (copies) {
        if (const auto b = m.get("bench")) c.string(*b);
        if (const auto d = m.get("dut")) c.string(*d);
        p.bench_file = copies->bench;
        p.dut_file = copies->dut;
    } else {
        if (const auto b = m.get("bench")) p.bench_file = read_relative_file(c, *b, base_dir);
        if (const auto d = m.get("dut")) p.dut_file = read_relative_file(c, *d, base_dir);
    }

    if (const auto ms = m.require("mountings")) {
        if (read_mountings(c, *ms, p) && method) check_mounting_requirements(c, *ms, *method, p);
    }
    if (const auto e = m.require("excitation")) read_excitation(c, *e, p.excitation);
    read_reports(c, m, plugins, p);
    if (const auto l = m.get("limits")) read_limits(c, *l, p.limits);
    if (const auto u = m.get("uncertainty")) read_uncertainty(c, *u, p.uncertainty);
}

}  // namespace

namespace {

procedure load_procedure_from(const std::string& text, const std::string& file,
                              const registry::plugin_registry& plugins,
                              const copied_files* copies) {
    const YAML::Node root = yaml_check::parse(text, file);
    std::vector<diagnostic> diags;
    checker c(file, diags);
    procedure p;
    p.file = file;
    read_procedure(c, root, plugins, p, copies);
    if (!diags.empty()) throw validation_error(std::move(diags));
    return p;
}

}  // namespace

procedure load_procedure_text(const std::string& text, const std::string& file,
                              const registry::plugin_registry& plugins) {
    return load_procedure_from(text, file, plugins, nullptr);
}

procedure load_procedure(const std::string& file, const registry::plugin_registry& plugins) {
    return load_procedure_from(yaml_check::read_text(file), file, plugins, nullptr);
}

procedure load_procedure(const std::string& file, const registry::plugin_registry& plugins,
                         const copied_files& copies) {
    return load_procedure_from(yaml_check::read_text(file), file, plugins, &copies);
}

}  // namespace triaxcal::procedure
