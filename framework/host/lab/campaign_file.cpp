// Campaign files (triaxcal-campaign/1, docs/campaigns.md), read with the procedure loader's
// rules: every key, type and range checked, every problem collected and thrown at once with its
// file:line:col. The limits and the reports are read by the procedure's own readers
// (procedure/metadata_reader.hpp), so a campaign accepts and refuses them in the same words.
#include "lab/campaign_file.hpp"

#include <filesystem>
#include <set>

#include "lab/assets.hpp"
#include "procedure/metadata_reader.hpp"
#include "recordset/sha256.hpp"
#include "triaxcal/yaml_check.hpp"

namespace triaxcal::lab {

namespace fs = std::filesystem;
using yaml_check::checker;
using yaml_check::field;
using yaml_check::map_view;

namespace {

std::optional<std::string> non_empty_string(checker& c, const field& f) {
    const auto s = c.string(f);
    if (s && s->empty()) {
        c.report(f, "must not be empty");
        return std::nullopt;
    }
    return s;
}

/// A procedure: YAML (*.yaml, *.yml) or Lua (*.lua).
void read_procedure_file(checker& c, const field& f, const fs::path& base, campaign_definition& d) {
    d.procedure = procedure::read_relative_file(c, f, base);
    if (d.procedure.empty()) return;
    const std::string ext = fs::path(d.procedure).extension().string();
    if (ext != ".yaml" && ext != ".yml" && ext != ".lua")
        c.report(f, "expected a YAML (*.yaml) or Lua (*.lua) procedure, got " + d.procedure);
}

void read_duts(checker& c, const field& f, const fs::path& base, campaign_definition& d) {
    if (f.value.IsMap()) {
        map_view m(c, f, {"query"});
        const auto q = m.require("query");
        if (!q) return;
        map_view qm(c, *q, {"model", "owner", "location"});
        if (!qm.is_map()) return;
        campaign_query query;
        query.where = c.where(*q);
        for (const char* key : {"model", "owner", "location"})
            if (const auto g = qm.get(key)) {
                const auto v = non_empty_string(c, *g);
                if (!v) continue;
                if (std::string(key) == "model") query.model = *v;
                if (std::string(key) == "owner") query.owner = *v;
                if (std::string(key) == "location") query.location = *v;
            }
        if (query.model.empty() && query.owner.empty() && query.location.empty() &&
            !qm.has("model") && !qm.has("owner") && !qm.has("location"))
            c.report(*q, "a query needs at least one of model, owner or location");
        d.query = query;
        return;
    }
    if (!f.value.IsSequence()) {
        c.report(f, "expected a list of assets or {query: {model, owner, location}}, got " +
                        yaml_check::describe(f.value));
        return;
    }
    const auto items = c.elements(f);
    if (items.empty()) c.report(f, "expected at least one asset, got an empty list");
    std::set<std::string> seen;
    for (const field& item : items) {
        campaign_dut_entry e;
        e.where = c.where(item);
        std::optional<std::string> asset;
        if (item.value.IsMap()) {
            map_view m(c, item, {"asset", "dut"});
            if (const auto a = m.require("asset")) asset = non_empty_string(c, *a);
            if (const auto g = m.get("dut")) e.dut_file = procedure::read_relative_file(c, *g, base);
        } else if (item.value.IsScalar()) {
            asset = non_empty_string(c, item);
        } else {
            c.report(item, "expected an asset id or {asset: ID, dut: FILE}, got " +
                               yaml_check::describe(item.value));
            continue;
        }
        if (!asset) continue;
        if (!seen.insert(*asset).second) {
            c.report(item, "asset " + *asset + " is listed twice");
            continue;
        }
        e.asset = *asset;
        d.duts.push_back(std::move(e));
    }
}

void read_dut_files(checker& c, const field& f, const fs::path& base, campaign_definition& d) {
    if (!f.value.IsMap()) {
        c.report(f, "expected a map of model: DUT file, got " + yaml_check::describe(f.value));
        return;
    }
    std::set<std::string> seen;
    for (auto it = f.value.begin(); it != f.value.end(); ++it) {
        const field key_field{YAML::Node(), it->first, f.path};
        const auto model = it->first.IsScalar() ? std::optional<std::string>(it->first.Scalar())
                                                : std::nullopt;
        if (!model || model->empty()) {
            c.report(key_field, "expected a model name as the key, got " +
                                    yaml_check::describe(it->first));
            continue;
        }
        const field value{it->first, it->second, yaml_check::child_path(f.path, *model)};
        if (!seen.insert(*model).second) {
            c.report(value, "model " + *model + " is given twice");
            continue;
        }
        const std::string file = procedure::read_relative_file(c, value, base);
        if (!file.empty()) d.dut_files[*model] = {file, c.where(value)};
    }
}

void read_campaign(checker& c, const YAML::Node& root, const fs::path& base, campaign_definition& d,
                   const registry::plugin_registry& plugins) {
    if (!yaml_check::check_format(c, root, campaign_format)) return;
    map_view m(c, field{YAML::Node(), root, ""},
               {"format", "id", "name", "duts", "dut_files", "procedure", "bench", "limits",
                "reports"});
    if (!m.is_map()) return;
    if (const auto f = m.require("id")) {
        if (const auto id = non_empty_string(c, *f)) {
            d.id = *id;
            for (const unsigned char ch : *id)
                if (ch <= ' ' || ch == 0x7f) {
                    c.report(*f, "must not contain spaces or control characters");
                    break;
                }
        }
    }
    if (const auto f = m.get("name")) d.name = c.string(*f).value_or("");
    if (const auto f = m.require("duts")) read_duts(c, *f, base, d);
    if (const auto f = m.get("dut_files")) read_dut_files(c, *f, base, d);
    if (const auto f = m.require("procedure")) read_procedure_file(c, *f, base, d);
    if (const auto f = m.require("bench")) d.bench = procedure::read_relative_file(c, *f, base);
    if (const auto f = m.get("limits")) {
        procedure::read_limits(c, *f, d.limits);
        d.limits_given = true;
        if (f->value.IsMap() && !f->value["main_tolerance_percent"] &&
            !f->value["transverse_max_percent"] && !f->value["offset_max"])
            c.report(*f, "names no limit: give main_tolerance_percent, transverse_max_percent or "
                         "offset_max");
    }
    if (m.has("reports")) {
        procedure::procedure p;
        procedure::read_reports(c, m, plugins, p);
        d.reports = std::move(p.reports);
        d.reports_given = true;
    }
}

}  // namespace

campaign_definition parse_campaign(const std::string& text, const std::string& file,
                                   const registry::plugin_registry& plugins) {
    const YAML::Node root = yaml_check::parse(text, file);
    std::vector<diagnostic> diags;
    checker c(file, diags);
    campaign_definition d;
    d.file = file;
    d.file_sha256 = recordset::sha256_hex(text);
    read_campaign(c, root, fs::path(file).parent_path(), d, plugins);
    if (!diags.empty()) throw validation_error(std::move(diags));
    return d;
}

campaign_definition read_campaign_file(const std::string& file,
                                       const registry::plugin_registry& plugins) {
    return parse_campaign(yaml_check::read_text(file), file, plugins);
}

std::vector<campaign_item> resolve_campaign_items(store::database& db,
                                                  const campaign_definition& def) {
    std::vector<diagnostic> diags;
    std::vector<campaign_item> items;
    const auto add = [&](const asset& a, const std::string& given_dut, const source_location& at) {
        campaign_item it;
        it.position = static_cast<int>(items.size()) + 1;
        it.asset_id = a.id;
        it.model = a.model;
        it.serial = a.serial;
        it.dut_file = given_dut;
        if (it.dut_file.empty()) {
            const auto f = def.dut_files.find(a.model);
            if (f != def.dut_files.end()) it.dut_file = f->second.file;
        }
        if (it.dut_file.empty())
            diags.push_back({at, "duts", "no DUT file for asset " + a.id + " (model \"" + a.model +
                                             "\"): give it as {asset: " + a.id +
                                             ", dut: FILE} or under dut_files: by model"});
        items.push_back(std::move(it));
    };
    if (def.query) {
        asset_filter f;
        f.model = def.query->model;
        f.owner = def.query->owner;
        f.location = def.query->location;
        f.kind = "dut";
        const auto found = list_assets(db, f);
        if (found.empty()) {
            std::string what;
            const auto part = [&](const char* k, const std::string& v) {
                if (!v.empty()) what += (what.empty() ? "" : ", ") + std::string(k) + " \"" + v + "\"";
            };
            part("model", f.model);
            part("owner", f.owner);
            part("location", f.location);
            diags.push_back({def.query->where, "duts.query",
                             "matches no asset of " + store::printable_locator(db.locator()) +
                                 " (non-retired DUTs with " + what + ")"});
        }
        for (const auto& a : found) add(a, "", def.query->where);
    }
    for (const auto& e : def.duts) {
        const auto a = find_asset(db, e.asset);
        if (!a) {
            std::vector<std::string> ids;
            for (const auto& x : list_assets(db, {})) ids.push_back(x.id);
            diags.push_back({e.where, "duts",
                             "no asset \"" + e.asset + "\" in " +
                                 store::printable_locator(db.locator()) +
                                 yaml_check::did_you_mean(e.asset, ids)});
            continue;
        }
        if (a->retired) {
            diags.push_back({e.where, "duts", "asset " + e.asset + " is retired (" +
                                                  a->retired_utc + ")"});
            continue;
        }
        if (a->kind != "dut") {
            diags.push_back({e.where, "duts", "asset " + e.asset + " is a " + a->kind +
                                                  " instrument, not a DUT"});
            continue;
        }
        add(*a, e.dut_file, e.where);
    }
    if (!diags.empty()) throw validation_error(std::move(diags));
    return items;
}

}  // namespace triaxcal::lab
