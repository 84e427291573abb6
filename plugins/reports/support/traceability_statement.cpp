#include "traceability_statement.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "triaxcal/error.hpp"

namespace triaxcal::report_support {

namespace {

using nlohmann::json;

std::string text_at(const json& j, const char* key, const std::string& path) {
    const auto it = j.find(key);
    if (it == j.end() || it->is_null()) return "";
    if (!it->is_string()) throw error(path + "." + key + ": expected a string");
    return it->get<std::string>();
}

}  // namespace

traceability_statement parse_traceability_record(std::string_view text, const std::string& source) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        throw error(source + ": not JSON: " + e.what());
    }
    if (!j.is_object() || !j.contains("format") || j["format"] != "triaxcal-traceability/1")
        throw error(source + ": not a triaxcal-traceability/1 record");
    traceability_statement s;
    const auto refs = j.find("references");
    if (refs == j.end() || !refs->is_array()) throw error(source + ": references: expected a list");
    for (std::size_t i = 0; i < refs->size(); ++i) {
        const json& r = (*refs)[i];
        const std::string path = source + ": references[" + std::to_string(i) + "]";
        if (!r.is_object()) throw error(path + ": expected an object");
        cited_standard c;
        c.role = text_at(r, "role", path);
        const std::string plugin = text_at(r, "plugin", path);
        const std::string asset = text_at(r, "asset", path);
        std::string model, serial, manufacturer;
        if (const auto in = r.find("instrument"); in != r.end() && in->is_object()) {
            model = text_at(*in, "model", path + ".instrument");
            serial = text_at(*in, "serial", path + ".instrument");
            manufacturer = text_at(*in, "manufacturer", path + ".instrument");
        }
        c.name = (model.empty() ? plugin : (manufacturer.empty() ? "" : manufacturer + " ") + model) +
                 " (" + c.role + ")";
        c.identification = asset.empty() ? "plugin " + plugin
                                         : "asset " + asset + (serial.empty() ? "" : ", serial " + serial);
        if (const auto cert = r.find("certificate"); cert != r.end() && cert->is_object()) {
            c.certificate = text_at(*cert, "number", path + ".certificate");
            c.issued_by = text_at(*cert, "issued_by", path + ".certificate");
            c.date = text_at(*cert, "date", path + ".certificate");
            c.traceable_to = text_at(*cert, "traceable_to", path + ".certificate");
        } else if (cert != r.end() && !cert->is_null()) {
            throw error(path + ".certificate: expected an object or null");
        }
        if (const auto check = r.find("check"); check != r.end() && check->is_object()) {
            c.status = text_at(*check, "status", path + ".check");
            c.due = text_at(*check, "due_utc", path + ".check").substr(0, 10);
        }
        s.standards.push_back(std::move(c));
    }
    if (const auto o = j.find("override"); o != j.end() && o->is_object()) {
        guard_override g;
        g.reason = text_at(*o, "reason", source + ": override");
        g.operator_name = text_at(*o, "operator", source + ": override");
        g.utc = text_at(*o, "utc", source + ": override");
        if (const auto a = o->find("assets"); a != o->end() && a->is_array())
            for (const auto& id : *a)
                if (id.is_string()) g.assets.push_back(id.get<std::string>());
        s.override_ = std::move(g);
    }
    if (!s.standards.empty()) s.source = "bench file";
    return s;
}

traceability_statement load_traceability(const std::string& record_file, const lab::lab_info& lab,
                                         const std::string& bench_id) {
    traceability_statement s;
    if (!record_file.empty()) {
        std::ifstream in(record_file, std::ios::binary);
        if (!in) throw error(record_file + ": cannot be read (the run's traceability record)");
        std::ostringstream text;
        text << in.rdbuf();
        if (text.str().size() > (1u << 20)) throw error(record_file + ": larger than 1 MiB");
        s = parse_traceability_record(text.str(), record_file);
    }
    if (!s.standards.empty()) return s;
    // The fallback: the lab file's reference standards of this bench.
    for (const auto* r : lab.standards_of(bench_id)) {
        cited_standard c;
        c.name = r->name;
        c.identification = r->identification;
        c.certificate = r->certificate;
        c.issued_by = r->calibrated_by;
        c.date = r->calibration_date;
        c.due = r->due_date;
        s.standards.push_back(std::move(c));
    }
    s.source = s.standards.empty() ? "" : "lab file";
    return s;
}

}  // namespace triaxcal::report_support
