// Reading a record set back: recordset.yaml with file:line:col diagnostics, then its CSVs.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "recordset/csv.hpp"
#include "recordset/recordset_io.hpp"
#include "triaxcal/error.hpp"

namespace triaxcal::recordset {

namespace fs = std::filesystem;

namespace {

/// Walks the index collecting every problem (one pass) instead of stopping at the first.
class index_reader {
public:
    explicit index_reader(std::string file) : file_(std::move(file)) {}

    void fail(const YAML::Node& n, const std::string& path, const std::string& message) {
        source_location where{file_, 0, 0};
        if (n.IsDefined() && n.Mark().line >= 0) {
            where.line = n.Mark().line + 1;
            where.column = n.Mark().column + 1;
        } else {
            where.line = last_line_;
            where.column = last_column_;
        }
        diags_.push_back({where, path, message});
    }

    /// Remember a parent node's position for messages about its missing children.
    void at(const YAML::Node& n) {
        if (n.IsDefined() && n.Mark().line >= 0) {
            last_line_ = n.Mark().line + 1;
            last_column_ = n.Mark().column + 1;
        }
    }

    void keys(const YAML::Node& map, const std::string& path, const std::set<std::string>& allowed) {
        if (!map.IsMap()) return;
        for (const auto& kv : map) {
            const std::string k = kv.first.as<std::string>();
            if (!allowed.count(k)) fail(kv.first, path.empty() ? k : path + "." + k, "unknown key");
        }
    }

    YAML::Node map(const YAML::Node& parent, const std::string& key, const std::string& path) {
        at(parent);
        const YAML::Node n = parent[key];
        if (!n.IsDefined()) {
            fail(parent, path, "missing required key");
            return {};
        }
        if (!n.IsMap()) {
            fail(n, path, "expected a map");
            return {};
        }
        return n;
    }

    std::string text(const YAML::Node& parent, const std::string& key, const std::string& path,
                     const std::string* fallback = nullptr) {
        at(parent);
        const YAML::Node n = parent.IsMap() ? parent[key] : YAML::Node();
        if (!n.IsDefined()) {
            if (fallback) return *fallback;
            fail(parent, path, "missing required key");
            return {};
        }
        if (!n.IsScalar()) {
            fail(n, path, "expected a string");
            return {};
        }
        return n.Scalar();
    }

    double number(const YAML::Node& parent, const std::string& key, const std::string& path,
                  const double* fallback = nullptr) {
        at(parent);
        const YAML::Node n = parent.IsMap() ? parent[key] : YAML::Node();
        if (!n.IsDefined()) {
            if (fallback) return *fallback;
            fail(parent, path, "missing required key");
            return 0;
        }
        return number_of(n, path);
    }

    double number_of(const YAML::Node& n, const std::string& path) {
        double v = 0;
        if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
            fail(n, path, "expected a number, got " + describe(n));
            return 0;
        }
        return v;
    }

    bool boolean(const YAML::Node& parent, const std::string& key, const std::string& path,
                 bool fallback) {
        const YAML::Node n = parent.IsMap() ? parent[key] : YAML::Node();
        if (!n.IsDefined()) return fallback;
        bool v = false;
        if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
            fail(n, path, "expected true or false, got " + describe(n));
            return fallback;
        }
        return v;
    }

    vec3 vector3(const YAML::Node& parent, const std::string& key, const std::string& path) {
        at(parent);
        const YAML::Node n = parent[key];
        vec3 v{0, 0, 0};
        if (!n.IsDefined()) {
            fail(parent, path, "missing required key");
        } else if (!n.IsSequence() || n.size() != 3) {
            fail(n, path, "expected a list of 3 numbers");
        } else {
            for (std::size_t i = 0; i < 3; ++i)
                v[i] = number_of(n[i], path + "[" + std::to_string(i) + "]");
        }
        return v;
    }

    mounting parse_mounting(const YAML::Node& n, const std::string& path) {
        if (!n.IsMap()) {
            fail(n, path, "expected a mounting map");
            return {};
        }
        const std::string vectors = "vectors";
        const std::string fixture = text(n, "fixture", path + ".fixture", &vectors);
        try {
            if (fixture == "axis") {
                keys(n, path, {"fixture", "axis", "up"});
                const std::string z = "z";
                return axis_mounting(text(n, "axis", path + ".axis"), text(n, "up", path + ".up", &z));
            }
            if (fixture == "clamp") {
                keys(n, path, {"fixture", "theta_deg", "alpha_deg"});
                return clamp_mounting(number(n, "theta_deg", path + ".theta_deg"),
                                      number(n, "alpha_deg", path + ".alpha_deg"));
            }
            if (fixture == "vectors") {
                keys(n, path, {"fixture", "motion", "up"});
                const vec3 m = vector3(n, "motion", path + ".motion");
                const vec3 u = vector3(n, "up", path + ".up");
                if (diags_.empty()) return vector_mounting(m, u);
                return {};
            }
            fail(n["fixture"], path + ".fixture",
                 "expected axis, clamp or vectors, got \"" + fixture + "\"");
        } catch (const error& e) {
            fail(n, path, e.what());
        }
        return {};
    }

    static std::string describe(const YAML::Node& n) {
        if (n.IsScalar()) return "\"" + n.Scalar() + "\"";
        if (n.IsSequence()) return "a list";
        if (n.IsMap()) return "a map";
        return "nothing";
    }

    std::vector<diagnostic>& diagnostics() { return diags_; }

private:
    std::string file_;
    std::vector<diagnostic> diags_;
    int last_line_ = 0, last_column_ = 0;
};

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
    YAML::Node root;
    try {
        root = YAML::Load(yaml_text);
    } catch (const YAML::Exception& e) {
        throw validation_error({{{file, e.mark.line + 1, e.mark.column + 1}, "", e.msg}});
    }
    index_reader in(file);
    record_set rs;
    if (!root.IsMap()) {
        in.fail(root, "", "expected a map with format, dut, reference and records");
        throw validation_error(in.diagnostics());
    }
    in.keys(root, "", {"format", "dut", "reference", "gravity_mps2", "run", "instruments", "records"});
    const std::string fmt = in.text(root, "format", "format");
    if (!fmt.empty() && fmt != format_string)
        in.fail(root["format"], "format",
                "expected \"" + std::string(format_string) + "\", got \"" + fmt + "\"");
    auto& h = rs.header;
    if (const YAML::Node dut = in.map(root, "dut", "dut"); dut.IsDefined()) {
        in.keys(dut, "dut", {"id", "output", "dc_response", "nominal_sensitivity"});
        h.dut_id = in.text(dut, "id", "dut.id");
        if (const YAML::Node out = in.map(dut, "output", "dut.output"); out.IsDefined()) {
            in.keys(out, "dut.output", {"kind", "unit"});
            const std::string kind = in.text(out, "kind", "dut.output.kind");
            if (kind == "analog") h.output = output_kind::analog;
            else if (kind != "digital" && !kind.empty())
                in.fail(out["kind"], "dut.output.kind", "expected digital or analog, got \"" + kind + "\"");
            h.unit = in.text(out, "unit", "dut.output.unit");
        }
        h.dc_response = in.boolean(dut, "dc_response", "dut.dc_response", true);
        const double one = 1.0;
        h.nominal_sensitivity = in.number(dut, "nominal_sensitivity", "dut.nominal_sensitivity", &one);
    }
    if (const YAML::Node ref = in.map(root, "reference", "reference"); ref.IsDefined()) {
        in.keys(ref, "reference", {"quantity", "unit"});
        const std::string q = in.text(ref, "quantity", "reference.quantity");
        if (q == "acceleration") h.reference = reference_quantity::acceleration;
        else if (q != "velocity" && !q.empty())
            in.fail(ref["quantity"], "reference.quantity",
                    "expected velocity or acceleration, got \"" + q + "\"");
        h.reference_unit = in.text(ref, "unit", "reference.unit");
    }
    const double g = standard_gravity;
    h.gravity_mps2 = in.number(root, "gravity_mps2", "gravity_mps2", &g);
    const YAML::Node recs = root["records"];
    if (!recs.IsDefined()) {
        in.at(root);
        in.fail(root, "records", "missing required key");
    } else if (!recs.IsSequence() && !recs.IsNull()) {
        in.fail(recs, "records", "expected a list");
    } else if (recs.IsSequence()) {
        for (std::size_t i = 0; i < recs.size(); ++i) {
            const YAML::Node e = recs[i];
            const std::string p = "records[" + std::to_string(i) + "]";
            if (!e.IsMap()) {
                in.fail(e, p, "expected a map");
                continue;
            }
            in.keys(e, p, {"file", "dut_file", "synchronized", "mounting", "mounting_index",
                           "frequency_hz", "repeat", "excitation"});
            record r;
            r.file = in.text(e, "file", p + ".file");
            r.synchronized = in.boolean(e, "synchronized", p + ".synchronized", true);
            if (!r.synchronized) r.dut_file = in.text(e, "dut_file", p + ".dut_file");
            in.at(e);
            if (e["mounting"].IsDefined()) r.mount = in.parse_mounting(e["mounting"], p + ".mounting");
            else in.fail(e, p + ".mounting", "missing required key");
            const double zero = 0;
            r.mounting_index = static_cast<int>(in.number(e, "mounting_index", p + ".mounting_index", &zero));
            r.frequency_hz = in.number(e, "frequency_hz", p + ".frequency_hz");
            if (e["frequency_hz"].IsDefined() && !(r.frequency_hz > 0))
                in.fail(e["frequency_hz"], p + ".frequency_hz", "expected a frequency > 0");
            r.repeat = static_cast<int>(in.number(e, "repeat", p + ".repeat", &zero));
            rs.records.push_back(std::move(r));
        }
    }
    if (!in.diagnostics().empty()) throw validation_error(in.diagnostics());
    for (auto& r : rs.records) load_samples(r, base);
    return rs;
}

record_set read(const fs::path& dir) {
    const fs::path index = dir / "recordset.yaml";
    std::ifstream f(index, std::ios::binary);
    if (!f) throw error(index.string() + ": cannot open (not a record set directory?)");
    std::stringstream ss;
    ss << f.rdbuf();
    return read_text(ss.str(), index.string(), dir);
}

run_metadata read_metadata(const fs::path& dir) {
    run_metadata m;
    try {
        const YAML::Node root = YAML::LoadFile((dir / "recordset.yaml").string());
        const YAML::Node run = root["run"];
        if (run.IsMap()) {
            m.procedure = run["procedure"].as<std::string>("");
            m.bench = run["bench"].as<std::string>("");
            m.method = run["method"].as<std::string>("");
            m.seed = run["seed"].as<unsigned long long>(0);
            m.started_utc = run["started_utc"].as<std::string>("");
            m.triaxcal_version = run["triaxcal_version"].as<std::string>("");
        }
        if (root["instruments"].IsMap())
            for (const auto& kv : root["instruments"])
                m.instruments[kv.first.as<std::string>()] = kv.second.as<std::string>("");
    } catch (const YAML::Exception&) {
        // Metadata is provenance only; an unreadable one leaves the fields empty.
    }
    return m;
}

}  // namespace triaxcal::recordset
