// The json report: the calibration result as results.json (triaxcal-results/1). Every double is
// written in its shortest round-trip form, so reading the file back gives the same bits.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "triaxcal/error.hpp"
#include "triaxcal/plugin.hpp"

namespace {

// ordered: keys stay in the documented order (format, method, dut, …) for a human reader.
using json = nlohmann::ordered_json;

/// A number, or null where the method did not determine it. JSON has no NaN or infinity:
/// those are written as null too (nlohmann would do the same, silently).
json number_or_null(std::optional<double> v) {
    if (!v || !std::isfinite(*v)) return nullptr;
    return *v;
}

json matrix(const triaxcal::optional_mat3& m) {
    json rows = json::array();
    for (const auto& row : m) {
        json cells = json::array();
        for (const auto& cell : row) cells.push_back(number_or_null(cell));
        rows.push_back(std::move(cells));
    }
    return rows;
}

json point_json(const triaxcal::calibration_point& p) {
    json j;
    j["frequency_hz"] = p.frequency_hz;
    j["sensitivity"] = matrix(p.sensitivity);
    j["phase_deg"] = matrix(p.phase_deg);
    if (p.offset) {
        j["offset"] = json::array();
        for (double q : *p.offset) j["offset"].push_back(number_or_null(q));
    } else {
        j["offset"] = nullptr;
    }
    j["fit"] = {{"residual_rms", number_or_null(p.residual_rms)},
                {"condition_number", number_or_null(p.condition_number)},
                {"records", p.records},
                {"dof", p.dof}};
    j["parameters"] = p.parameters;
    if (!p.covariance.empty()) {
        const std::size_t n = p.parameters.size();
        if (n * n != p.covariance.size())
            throw triaxcal::error("json report: point at " + std::to_string(p.frequency_hz) +
                                  " Hz has " + std::to_string(p.covariance.size()) +
                                  " covariance entries for " + std::to_string(n) + " parameters");
        json rows = json::array();
        for (std::size_t r = 0; r < n; ++r) {
            json row = json::array();
            for (std::size_t c = 0; c < n; ++c) row.push_back(number_or_null(p.covariance[r * n + c]));
            rows.push_back(std::move(row));
        }
        j["covariance"] = std::move(rows);
    }
    return j;
}

json result_json(const triaxcal::run_info& run, const triaxcal::calibration_result& r) {
    json j;
    j["format"] = r.format;
    j["method"] = r.method;
    j["dut"] = {{"id", r.dut_id}};
    j["unit"] = r.unit;
    j["verdict"] = triaxcal::to_string(r.outcome);
    j["notes"] = r.notes;
    j["run"] = {{"procedure", run.procedure},
                {"bench", run.bench_id},
                {"seed", run.seed},
                {"started_utc", run.started_utc},
                {"triaxcal_version", run.triaxcal_version}};
    j["points"] = json::array();
    for (const auto& p : r.points) j["points"].push_back(point_json(p));
    return j;
}

class json_report final : public triaxcal::report {
public:
    explicit json_report(const triaxcal::parameter_map& settings)
        : indent_(static_cast<int>(settings.number_or("indent", 2))) {}

    void on_result(const triaxcal::run_info& run, const triaxcal::calibration_result& r) override {
        namespace fs = std::filesystem;
        const fs::path dir(run.output_dir);
        const fs::path file = dir / "results.json", partial = dir / "results.json.part";
        const std::string text = result_json(run, r).dump(indent_ > 0 ? indent_ : -1) + "\n";
        std::error_code ec;
        fs::create_directories(dir, ec);
        {
            std::ofstream out(partial, std::ios::binary);
            out << text;
            if (!out.flush()) throw triaxcal::error("json report: cannot write " + partial.string());
        }
        // Written aside and renamed, so a reader never sees half a results file.
        fs::rename(partial, file, ec);
        if (ec) throw triaxcal::error("json report: cannot create " + file.string() + ": " + ec.message());
    }

private:
    int indent_;
};

}  // namespace

TRIAXCAL_REPORT_PLUGIN("json", "1.0.0", json_report)
