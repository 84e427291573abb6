// Reading a record set back: recordset.yaml checked in one pass with the same reader as the
// input files (file:line:col diagnostics, unknown keys with suggestions), then its CSVs, each
// read confined to the record set and bounded by the size its index states.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <limits>
#include <map>

#include "triaxcal/yaml_check.hpp"
#include "procedure/mounting_reader.hpp"
#include "recordset/confined_file.hpp"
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

/// What the index says of a record's files beyond the record itself.
struct file_bounds {
    std::uintmax_t bytes = legacy_max_bytes;
    std::uintmax_t dut_bytes = legacy_max_bytes;
};

/// The files named so far, each with where it was named first (a record listed twice would be
/// analyzed twice, as if measured twice).
using names_seen = std::map<std::string, std::string>;

/// A record file's name, refused when it leaves the record set or was named before.
std::string read_file_name(checker& c, const field& f, names_seen& seen) {
    std::string name = c.string(f).value_or("");
    if (!f.value.IsScalar()) return name;
    if (const std::string p = confined_name_problem(name); !p.empty()) {
        c.report(f, "refused: " + p);
        return name;
    }
    const std::string key = fs::path(name).lexically_normal().string();
    const std::string here = f.path;
    if (const auto [it, fresh] = seen.emplace(key, here); !fresh)
        c.report(f, "\"" + name + "\" is listed twice (also at " + it->second + ")");
    return name;
}

std::uintmax_t read_bytes(checker& c, const field& f) {
    const auto n = c.integer(f, 0, std::numeric_limits<int>::max());
    return n ? static_cast<std::uintmax_t>(*n) : 0;
}

void read_record(checker& c, const field& f, bool sized, names_seen& seen, std::vector<record>& out,
                 std::vector<file_bounds>& bounds) {
    map_view m(c, f,
               {"file", "bytes", "dut_file", "dut_bytes", "synchronized", "mounting",
                "mounting_index", "frequency_hz", "repeat", "excitation", "environment"});
    if (!m.is_map()) return;
    record r;
    file_bounds b;
    if (const auto s = m.get("synchronized")) r.synchronized = c.boolean(*s).value_or(true);
    if (const auto file = m.require("file")) r.file = read_file_name(c, *file, seen);
    const auto size_of = [&](const char* key) -> std::optional<std::uintmax_t> {
        if (sized) {
            if (const auto n = m.require(key)) return read_bytes(c, *n);
        } else if (const auto n = m.get(key)) {
            c.report(*n, std::string(key) + " is new in " + format_string);
        }
        return std::nullopt;
    };
    if (const auto n = size_of("bytes")) b.bytes = *n;
    if (!r.synchronized) {
        if (const auto d = m.require("dut_file")) r.dut_file = read_file_name(c, *d, seen);
        if (const auto n = size_of("dut_bytes")) b.dut_bytes = *n;
    } else {
        if (const auto d = m.get("dut_file"))
            c.report(*d, "only for records with synchronized: false");
        if (const auto d = m.get("dut_bytes"))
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
    bounds.push_back(b);
}

/// `inputs`: role → {file, bytes, sha256}, the copies of the run's input files.
void read_inputs(checker& c, const field& f, names_seen& seen) {
    map_view m(c, f, {"procedure", "bench", "dut", "budget", "lab", "traceability"});
    if (!m.is_map()) return;
    for (const char* role : {"procedure", "bench", "dut", "budget", "lab", "traceability"}) {
        const auto e = m.get(role);
        if (!e) continue;
        map_view copy(c, *e, {"file", "bytes", "sha256"});
        if (!copy.is_map()) continue;
        if (const auto file = copy.require("file")) read_file_name(c, *file, seen);
        if (const auto n = copy.require("bytes")) read_bytes(c, *n);
        if (const auto h = copy.require("sha256")) {
            const std::string hex = c.string(*h).value_or("");
            if (h->value.IsScalar() &&
                (hex.size() != 64 ||
                 hex.find_first_not_of("0123456789abcdef") != std::string::npos))
                c.report(*h, "expected 64 lower-case hex digits (a SHA-256)");
        }
    }
}

std::vector<std::vector<double>> read_csv_confined(const fs::path& base, const std::string& name,
                                                   std::uintmax_t max_bytes,
                                                   const std::string& index,
                                                   const std::vector<std::string>& columns) {
    return parse_csv(read_confined(base, name, max_bytes, index), (base / name).string(), columns);
}

void load_samples(record& r, const file_bounds& b, const fs::path& base, const std::string& index) {
    if (r.synchronized) {
        auto c = read_csv_confined(base, r.file, b.bytes, index, {"t_s", "ref", "x", "y", "z"});
        r.t = std::move(c[0]);
        r.ref = std::move(c[1]);
        for (int i = 0; i < 3; ++i) r.dut[i] = std::move(c[2 + i]);
    } else {
        auto c = read_csv_confined(base, r.file, b.bytes, index, {"t_s", "ref"});
        r.t = std::move(c[0]);
        r.ref = std::move(c[1]);
        auto d = read_csv_confined(base, r.dut_file, b.dut_bytes, index, {"t_s", "x", "y", "z"});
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
    std::vector<file_bounds> bounds;
    const field top{YAML::Node(), root, ""};
    const std::string stated = stated_format(root);
    const bool legacy =
        std::find(std::begin(legacy_format_strings), std::end(legacy_format_strings), stated) !=
        std::end(legacy_format_strings);
    if (yaml_check::check_format(c, root, legacy ? stated.c_str() : format_string)) {
        map_view m(c, top,
                   {"format", "dut", "reference", "gravity_mps2", "run", "inputs", "instruments",
                    "records"});
        if (m.is_map()) {
            names_seen seen;
            if (const auto d = m.require("dut")) read_dut(c, *d, rs.header);
            if (const auto r = m.require("reference")) read_reference(c, *r, rs.header);
            if (const auto g = m.get("gravity_mps2"))
                rs.header.gravity_mps2 = c.number(*g, yaml_check::positive()).value_or(standard_gravity);
            if (const auto in = m.get("inputs")) {
                if (legacy)
                    c.report(*in, std::string("inputs is new in ") + format_string);
                else
                    read_inputs(c, *in, seen);
            }
            if (const auto recs = m.require("records"))
                if (!recs->value.IsNull())
                    for (const auto& e : c.elements(*recs))
                        read_record(c, e, !legacy, seen, rs.records, bounds);
        }
    }
    if (!diags.empty()) throw validation_error(diags);
    for (std::size_t k = 0; k < rs.records.size(); ++k)
        load_samples(rs.records[k], bounds[k], base, file);
    return rs;
}

/// The index itself is bounded too (a /dev/zero in its place must not exhaust memory).
constexpr std::uintmax_t max_index_bytes = 64ull << 20;

record_set read(const fs::path& dir) {
    const fs::path index = dir / "recordset.yaml";
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(index, ec)))
        throw error(index.string() + ": no such file (not a record set directory?)");
    return read_text(read_confined(dir, "recordset.yaml", max_index_bytes, index.string()),
                     index.string(), dir);
}

run_metadata read_metadata(const fs::path& dir) {
    run_metadata m;
    try {
        const fs::path index = dir / "recordset.yaml";
        const YAML::Node root =
            YAML::Load(read_confined(dir, "recordset.yaml", max_index_bytes, index.string()));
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
        if (const YAML::Node in = root["inputs"]; in.IsDefined() && in.IsMap())
            for (const auto& kv : in) {
                input_copy i;
                i.role = kv.first.as<std::string>("");
                i.file = kv.second["file"].as<std::string>("");
                i.bytes = kv.second["bytes"].as<std::uintmax_t>(0);
                i.sha256 = kv.second["sha256"].as<std::string>("");
                m.inputs.push_back(std::move(i));
            }
        if (const YAML::Node ids = root["instruments"]; ids.IsDefined() && ids.IsMap())
            for (const auto& kv : ids)
                m.instruments[kv.first.as<std::string>("")] = kv.second.as<std::string>("");
    } catch (const YAML::Exception&) {
        // Metadata is provenance only; an unreadable one leaves the fields empty.
    } catch (const error&) {
        // The same for an index refused by read_confined: read() says why when it is read.
    }
    return m;
}

}  // namespace triaxcal::recordset
