// bench.yaml (format triaxcal-bench/1, docs/bench-format.md): each role bound to an instrument
// plugin that exists, is an instrument and can fill the role; settings checked against its
// manifest; the exciter's limits read and handed to it as the reserved limit.* settings.
#include <algorithm>

#include "procedure/loader.hpp"

#include <filesystem>

#include "budget/budget_file.hpp"
#include "procedure/metadata_reader.hpp"
#include "procedure/plugin_lookup.hpp"
#include "triaxcal/yaml_check.hpp"

namespace triaxcal::procedure {

namespace {

using yaml_check::checker;
using yaml_check::field;
using yaml_check::map_view;

constexpr const char* bench_format = "triaxcal-bench/1";
constexpr const char* default_positioner = "operator-prompt";

/// Settings the host sets on the exciter from roles.exciter.limits (docs/plugin-manifest).
const std::vector<std::string> reserved_exciter_settings = {
    "limit.stroke_m", "limit.velocity_mps", "limit.acceleration_mps2", "limit.min_frequency_hz",
    "limit.max_frequency_hz"};

std::optional<exciter_limits> read_limits(checker& c, const field& f) {
    map_view m(c, f, {"stroke_m", "velocity_mps", "acceleration_mps2", "frequency_hz"});
    if (!m.is_map()) return std::nullopt;
    const auto number = [&](const char* key) -> std::optional<double> {
        const auto g = m.require(key);
        return g ? c.number(*g, yaml_check::positive()) : std::nullopt;
    };
    const auto stroke = number("stroke_m");
    const auto velocity = number("velocity_mps");
    const auto acceleration = number("acceleration_mps2");
    std::optional<std::vector<double>> range;
    if (const auto g = m.require("frequency_hz")) {
        range = c.numbers(*g, 2, yaml_check::positive());
        if (range && (*range)[0] >= (*range)[1]) {
            c.report(*g,
                     "expected [min, max] with min < max, got " + yaml_check::describe(g->value));
            range.reset();
        }
    }
    if (!stroke || !velocity || !acceleration || !range) return std::nullopt;
    return exciter_limits{*stroke, *velocity, *acceleration, (*range)[0], (*range)[1]};
}

void set_reserved_limits(parameter_map& settings, const exciter_limits& l) {
    settings.set("limit.stroke_m", l.stroke_m);
    settings.set("limit.velocity_mps", l.velocity_mps);
    settings.set("limit.acceleration_mps2", l.acceleration_mps2);
    settings.set("limit.min_frequency_hz", l.min_frequency_hz);
    settings.set("limit.max_frequency_hz", l.max_frequency_hz);
}

/// The instrument manifest of `id` if it can fill `role` (reported otherwise).
const registry::manifest* instrument_for(checker& c, const field& f,
                                         const registry::plugin_registry& plugins,
                                         const std::string& id, const std::string& role) {
    const registry::manifest* m = find_plugin(c, f, plugins, id, "instrument");
    if (!m) return nullptr;
    if (std::find(m->roles.begin(), m->roles.end(), role) == m->roles.end()) {
        c.report(f, "'" + id + "' cannot fill the " + role + " role (it fills " +
                        (m->roles.empty() ? std::string("none")
                                          : yaml_check::join_alternatives(m->roles)) +
                        ")");
        return nullptr;
    }
    return m;
}

/// yyyy-mm-dd naming a day of the Gregorian calendar.
bool is_iso_date(const std::string& s) {
    if (s.size() != 10 || s[4] != '-' || s[7] != '-') return false;
    for (std::size_t i : {0, 1, 2, 3, 5, 6, 8, 9})
        if (s[i] < '0' || s[i] > '9') return false;
    const int y = std::stoi(s.substr(0, 4)), mo = std::stoi(s.substr(5, 2)),
              d = std::stoi(s.substr(8, 2));
    if (mo < 1 || mo > 12 || d < 1) return false;
    static const int days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    return d <= days[mo - 1] + (mo == 2 && leap ? 1 : 0);
}

/// A non-empty string with no whitespace or control character (an asset id as the store keeps
/// it, lab/assets.cpp).
std::optional<std::string> asset_id(checker& c, const field& f) {
    const std::size_t before = c.count();
    auto id = c.string(f);
    if (!id || c.count() != before) return std::nullopt;
    if (id->empty()) {
        c.report(f, "must not be empty");
        return std::nullopt;
    }
    for (const unsigned char ch : *id)
        if (ch <= ' ' || ch == 0x7f) {
            c.report(f, "an asset id has no spaces or control characters, got \"" + *id + "\"");
            return std::nullopt;
        }
    return id;
}

std::optional<reference_certificate> read_certificate(checker& c, const field& f) {
    map_view m(c, f, {"number", "issued_by", "date", "traceable_to"});
    if (!m.is_map()) return std::nullopt;
    reference_certificate cert;
    cert.where = c.where_key(f);
    bool ok = true;
    const auto text = [&](const char* key, bool required, std::string& out) {
        const auto g = required ? m.require(key) : m.get(key);
        if (!g) {
            ok = ok && !required;
            return;
        }
        const std::size_t before = c.count();
        out = c.string(*g).value_or("");
        if (c.count() != before) {
            ok = false;
        } else if (out.empty()) {
            c.report(*g, "must not be empty");
            ok = false;
        }
    };
    text("number", true, cert.number);
    text("issued_by", true, cert.issued_by);
    text("traceable_to", false, cert.traceable_to);
    if (const auto g = m.require("date")) {
        const std::size_t before = c.count();
        cert.date = c.string(*g).value_or("");
        if (c.count() == before && !is_iso_date(cert.date)) {
            c.report(*g, "expected a date yyyy-mm-dd, got " + yaml_check::describe(g->value));
            ok = false;
        } else if (c.count() != before) {
            ok = false;
        }
    } else {
        ok = false;
    }
    if (!ok) return std::nullopt;
    return cert;
}

void read_role(checker& c, const field& f, const std::string& role,
               const registry::plugin_registry& plugins, bench_description& b) {
    const bool is_exciter = role == "exciter";
    std::vector<std::string> keys =
        is_exciter ? std::vector<std::string>{"plugin", "limits", "ramp_s", "settings"}
                   : std::vector<std::string>{"plugin", "settings"};
    const bool reference = is_reference_role(role);
    if (reference) {
        keys.push_back("asset");
        keys.push_back("certificate");
    } else if (f.value.IsMap()) {
        // Said plainly rather than as an unknown key: only a reference instrument has these.
        for (const char* key : {"asset", "certificate"})
            if (const YAML::Node k = f.value[key]; k.IsDefined())
                c.report(c.where(k), yaml_check::child_path(f.path, key),
                         std::string("only the reference instruments (roles reference, daq, "
                                     "environment) name a lab-store asset or a certificate; ") +
                             (role == "dut" ? "the DUT is the item calibrated"
                                            : "the " + role + " is not one"));
    }
    // The keys refused above are not reported a second time as unknown.
    map_view m(c, f,
               reference ? keys
                         : [&] {
                               std::vector<std::string> k = keys;
                               if (f.value.IsMap())
                                   for (const char* key : {"asset", "certificate"})
                                       if (f.value[key].IsDefined()) k.push_back(key);
                               return k;
                           }());
    if (!m.is_map()) return;
    role_binding binding;
    binding.role = role;
    binding.where = c.where_key(f);
    if (reference) {
        if (const auto a = m.get("asset")) {
            binding.asset = asset_id(c, *a).value_or("");
            binding.asset_where = c.where(*a);
        }
        if (const auto cert = m.get("certificate")) binding.certificate = read_certificate(c, *cert);
    }

    const auto settings = m.get("settings");
    if (is_exciter && settings && settings->value.IsMap()) {
        for (const auto& kv : settings->value) {
            if (!kv.first.IsScalar()) continue;
            const std::string& name = kv.first.Scalar();
            if (std::find(reserved_exciter_settings.begin(), reserved_exciter_settings.end(),
                          name) != reserved_exciter_settings.end())
                c.report(c.where(kv.first), yaml_check::child_path(settings->path, name),
                         "is set by the host from roles.exciter.limits; give it there");
        }
    }
    if (const auto p = m.require("plugin")) {
        if (const auto id = c.string(*p)) {
            binding.plugin = *id;
            if (const auto* manifest = instrument_for(c, *p, plugins, *id, role))
                check_plugin_parameters(c, *manifest, settings,
                                        yaml_check::child_path(f.path, "settings"), binding.where,
                                        binding.settings);
        }
    }
    if (is_exciter) {
        if (const auto l = m.require("limits")) {
            if (const auto limits = read_limits(c, *l)) {
                b.limits = *limits;
                set_reserved_limits(binding.settings, *limits);
            }
        }
        if (const auto r = m.get("ramp_s"))
            b.ramp_s = c.number(*r, yaml_check::positive()).value_or(1.0);
    }
    b.roles[role] = std::move(binding);
}

void read_bench(checker& c, const YAML::Node& root, const registry::plugin_registry& plugins,
                bench_description& b, const copied_files* copies) {
    if (!yaml_check::check_format(c, root, bench_format)) return;
    map_view m(c, field{YAML::Node(), root, ""},
               {"format", "id", "description", "roles", "budget", "lab"});
    if (!m.is_map()) return;
    if (const auto f = m.get("lab")) {
        // The lab file of the reports (a missing one reported at this key); a run directory's
        // bench names the run's copy. Its content is the report plugin's to check.
        if (copies) {
            const std::size_t before = c.count();
            if (c.string(*f)) b.lab_file = copies->lab;
            if (c.count() == before && b.lab_file.empty())
                c.report(*f, "the run directory holds no copy of this lab file");
        } else {
            b.lab_file = read_relative_file(c, *f, std::filesystem::path(c.file()).parent_path());
        }
    }
    if (const auto f = m.get("budget")) {
        // The bench's uncertainty budget, checked with the bench so that a bad budget stops a
        // run before anything moves; a missing file is reported at this key, the budget's own
        // errors keep their file and line. A run directory's bench loads the run's copy.
        const std::size_t before = c.count();
        std::string file;
        if (copies) {
            if (c.string(*f)) file = copies->budget;
            if (c.count() == before && file.empty())
                c.report(*f, "the run directory holds no copy of this budget");
        } else {
            file = read_relative_file(c, *f, std::filesystem::path(c.file()).parent_path());
        }
        if (c.count() == before) {
            try {
                b.budget = budget::load_budget(file);
            } catch (const validation_error& e) {
                for (const auto& d : e.diagnostics()) c.diagnostics().push_back(d);
            }
        }
    }
    if (const auto id = m.require("id")) {
        b.id = c.string(*id).value_or("");
        if (id->value.IsScalar() && b.id.empty()) c.report(*id, "must not be empty");
    }
    if (const auto d = m.get("description")) c.string(*d);

    const auto roles_field = m.require("roles");
    if (!roles_field) return;
    map_view roles(c, *roles_field, {"exciter", "reference", "daq", "dut", "positioner", "environment"});
    if (!roles.is_map()) return;
    for (const char* role : {"exciter", "reference", "daq", "dut"})
        if (const auto r = roles.require(role)) read_role(c, *r, role, plugins, b);

    if (const auto r = roles.get("environment")) read_role(c, *r, "environment", plugins, b);
    if (const auto r = roles.get("positioner")) {
        read_role(c, *r, "positioner", plugins, b);
        return;
    }
    // No positioner: the operator mounts the DUT when prompted.
    role_binding binding;
    binding.role = "positioner";
    binding.plugin = default_positioner;
    binding.where = c.where_key(*roles_field);
    const registry::manifest* prompt = plugins.find(default_positioner, "instrument");
    if (!prompt) {
        c.report(binding.where, "roles.positioner",
                 "not given, and the default positioner operator-prompt is not installed");
        return;
    }
    check_plugin_parameters(c, *prompt, std::nullopt, "roles.positioner.settings", binding.where,
                            binding.settings);
    b.roles["positioner"] = std::move(binding);
}

}  // namespace

bool is_reference_role(const std::string& role) {
    return role == "reference" || role == "daq" || role == "environment";
}

namespace {

bench_description load_bench_from(const std::string& file, const registry::plugin_registry& plugins,
                                  const copied_files* copies) {
    const YAML::Node root = yaml_check::parse(yaml_check::read_text(file), file);
    std::vector<diagnostic> diags;
    checker c(file, diags);
    bench_description b;
    b.file = file;
    read_bench(c, root, plugins, b, copies);
    if (!diags.empty()) throw validation_error(std::move(diags));
    return b;
}

}  // namespace

bench_description load_bench(const std::string& file, const registry::plugin_registry& plugins) {
    return load_bench_from(file, plugins, nullptr);
}

bench_description load_bench(const std::string& file, const registry::plugin_registry& plugins,
                             const copied_files& copies) {
    return load_bench_from(file, plugins, &copies);
}

}  // namespace triaxcal::procedure
