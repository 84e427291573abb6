// Reading a record set back: recordset.yaml checked in one pass with the same reader as the
// input files (file:line:col diagnostics, unknown keys with suggestions), then its CSVs.
#include <fstream>
#include <sstream>

#include "procedure/mounting_reader.hpp"
#include "input/yaml_check.hpp"
#include "recordset/csv.hpp"
#include "recordset/recordset_io.hpp"
#include "triaxcal/error.hpp"

namespace triaxcal::recordset {

namespace fs = std::filesystem;
using yaml_check::checker;
using yaml_check::field;
using yaml_check::map_view;

namespace {

void read_dut(checker& c, const field& f, record_set_header& h) {
    map_view m(c, f, {"id", "output", "dc_response", "nominal_sensitivity"});
    if (!m.is_map()) return;
    if (const auto id = m.require("id")) h.dut_id = c.string(*id).value_or("");
    if (const auto o = m.require("output")) {
        map_view out(c, *o, {"kind", "unit"});
        if (out.is_map()) {
            if (const auto k = out.require("kind"))
                if (const auto kind = c.choice(*k, {"digital", "analog"}))
                    h.output = *kind == "digital" ? output_kind::digital : output_kind::analog;
            if (const auto u = out.require("unit")) h.unit = c.string(*u).value_or("");
        }
    }
    if (const auto dc = m.get("dc_response")) h.dc_response = c.boolean(*dc).value_or(true);
    if (const auto s = m.get("nominal_sensitivity"))
        h.nominal_sensitivity = c.number(*s, yaml_check::positive()).value_or(1.0);
}

void read_reference(checker& c, const field& f, record_set_header& h) {
    map_view m(c, f, {"quantity", "unit"});
    if (!m.is_map()) return;
    if (const auto q = m.require("quantity"))
        if (const auto v = c.choice(*q, {"velocity", "acceleration"}))
            h.reference = *v == "velocity" ? reference_quantity::velocity : reference_quantity::acceleration;
    if (const auto u = m.require("unit")) h.reference_unit = c.string(*u).value_or("");
}

/// The `format:` a file states, "" when it states none (read without indexing the node: indexing
/// a malformed map can throw, and the reader must only ever report).
std::string stated_format(const YAML::Node& root) {
    if (!root.IsMap()) return "";
    for (const auto& kv : root)
        if (kv.first.IsScalar() && kv.first.Scalar() == "format" && kv.second.IsScalar())
            return kv.second.Scalar();
    return "";
}

void read_record(checker& c, const field& f, std::vector<record>& out) {
    map_view m(c, f, {"file", "dut_file", "synchronized", "mounting", "mounting_index",
                      "frequency_hz", "repeat", "excitation", "environment"});
    if (!m.is_map()) return;
    record r;
    if (const auto s = m.get("synchronized")) r.synchronized = c.boolean(*s).value_or(true);
    if (const auto file = m.require("file")) r.file = c.string(*file).value_or("");
    if (!r.synchronized) {
        if (const auto d = m.require("dut_file")) r.dut_file = c.string(*d).value_or("");
    } else if (const auto d = m.get("dut_file")) {
        c.report(*d, "only for records with synchronized: false");
    }
    if (const auto mf = m.require("mounting")) {
        std::string instruction;
        if (const auto mount = procedure::read_mounting(c, *mf, instruction)) r.mount = *mount;
    }
    if (const auto i = m.get("mounting_index")) r.mounting_index = c.integer(*i, 0, 1000000).value_or(0);
    if (const auto fr = m.require("frequency_hz"))
        r.frequency_hz = c.number(*fr, yaml_check::positive()).value_or(0);
    if (const auto rep = m.get("repeat")) r.repeat = c.integer(*rep, 0, 1000000).value_or(0);
    if (const auto env = m.get("environment")) {
        map_view e(c, *env, {"temperature_c", "humidity_percent"});
        if (const auto t = e.get("temperature_c")) r.temperature_c = c.number(*t, {-100.0, 200.0, false});
        if (const auto h = e.get("humidity_percent")) r.humidity_percent = c.number(*h, {0.0, 100.0, false});
    }
    // `excitation` is provenance (as commanded); its presence is allowed, its content not needed.
    out.push_back(std::move(r));
}

void load_samples(record& r, const fs::path& base) {
    if (r.synchronized) {
        auto c = read_csv(base / r.file, {"t_s", "ref", "x", "y", "z"});
        r.t = std::move(c[0]);
        r.ref = std::move(c[1]);
        for (int i = 0; i < 3; ++i) r.dut[i] = std::move(c[2 + i]);
    } else {
        auto c = read_csv(base / r.file, {"t_s", "ref"});
        r.t = std::move(c[0]);
        r.ref = std::move(c[1]);
        auto d = read_csv(base / r.dut_file, {"t_s", "x", "y", "z"});
        r.dut_t = std::move(d[0]);
        for (int i = 0; i < 3; ++i) r.dut[i] = std::move(d[1 + i]);
    }
}

}  // namespace

record_set read_text(const std::string& yaml_text, const std::string& file, const fs::path& base) {
    const YAML::Node root = yaml_check::parse(yaml_text, file);
    std::vector<diagnostic> diags;
    checker c(file, diags);
    record_set rs;
    const field top{YAML::Node(), root, ""};
    if (yaml_check::check_format(c, root, stated_format(root) == legacy_format_string ? legacy_format_string
                                                                               : format_string)) {
        map_view m(c, top, {"format", "dut", "reference", "gravity_mps2", "run", "instruments", "records"});
        if (m.is_map()) {
            if (const auto d = m.require("dut")) read_dut(c, *d, rs.header);
            if (const auto r = m.require("reference")) read_reference(c, *r, rs.header);
            if (const auto g = m.get("gravity_mps2"))
                rs.header.gravity_mps2 = c.number(*g, yaml_check::positive()).value_or(standard_gravity);
            if (const auto recs = m.require("records"))
                if (!recs->value.IsNull())
                    for (const auto& e : c.elements(*recs)) read_record(c, e, rs.records);
        }
    }
    if (!diags.empty()) throw validation_error(diags);
    for (auto& r : rs.records) load_samples(r, base);
    return rs;
}

record_set read(const fs::path& dir) {
    const fs::path index = dir / "recordset.yaml";
    if (!fs::exists(index)) throw error(index.string() + ": no such file (not a record set directory?)");
    return read_text(yaml_check::read_text(index.string()), index.string(), dir);
}

run_metadata read_metadata(const fs::path& dir) {
    run_metadata m;
    try {
        const YAML::Node root = YAML::LoadFile((dir / "recordset.yaml").string());
        const YAML::Node run = root["run"];
        if (run.IsMap()) {
            m.procedure = run["procedure"].as<std::string>("");
            m.bench = run["bench"].as<std::string>("");
            m.dut = run["dut"].as<std::string>("");
            m.method = run["method"].as<std::string>("");
            m.seed = run["seed"].as<unsigned long long>(0);
            m.started_utc = run["started_utc"].as<std::string>("");
            m.triaxcal_version = run["triaxcal_version"].as<std::string>("");
        }
        if (root["instruments"].IsMap())
            for (const auto& kv : root["instruments"])
                m.instruments[kv.first.as<std::string>("")] = kv.second.as<std::string>("");
    } catch (const YAML::Exception&) {
        // Metadata is provenance only; an unreadable one leaves the fields empty.
    }
    return m;
}

}  // namespace triaxcal::recordset
