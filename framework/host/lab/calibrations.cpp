#include "lab/calibrations.hpp"

#include <nlohmann/json.hpp>
#include <pwd.h>
#include <soci/soci.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <random>

#include "lab/assets.hpp"
#include "lab/due.hpp"
#include "lab/traceability.hpp"
#include "recordset/confined_file.hpp"
#include "recordset/recordset_io.hpp"
#include "recordset/sha256.hpp"
#include "triaxcal/results_json.hpp"

namespace triaxcal::lab {

namespace fs = std::filesystem;

namespace {

std::string file_sha256(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw error(p.string() + ": cannot be read");
    recordset::sha256 h;
    char buf[1 << 16];
    while (in) {
        in.read(buf, sizeof buf);
        h.update(std::string_view(buf, static_cast<std::size_t>(in.gcount())));
    }
    return h.hex();
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw error(p.string() + ": cannot be read");
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

nlohmann::json range_json(double mean_sum, std::size_t n, double lo, double hi) {
    return {{"mean", mean_sum / static_cast<double>(n)}, {"min", lo}, {"max", hi}};
}

/// A value bound as NULL when absent.
struct nullable {
    double value = 0;
    soci::indicator ind = soci::i_null;
    explicit nullable(const std::optional<double>& v)
        : value(v.value_or(0)), ind(v ? soci::i_ok : soci::i_null) {}
};

}  // namespace

run_location locate_run(const fs::path& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw error(dir.string() + ": not a directory");
    run_location l;
    l.results_file = dir / "results.json";
    if (!fs::is_regular_file(l.results_file, ec))
        throw error(dir.string() + ": no results.json (a run that did not finish records nothing)");
    if (fs::is_regular_file(dir / "recordset.yaml", ec)) {
        l.record_set = dir;
    } else {
        const fs::path up = fs::absolute(dir).lexically_normal().parent_path();
        if (up.filename() == "analyses" && fs::is_regular_file(up.parent_path() / "recordset.yaml", ec))
            l.record_set = up.parent_path();
        else
            throw error(dir.string() + ": no recordset.yaml here or two levels up (DIR/analyses/TIME)");
    }
    return l;
}

std::string record_set_sha256(const fs::path& dir) {
    std::vector<std::string> files = {"recordset.yaml"};
    for (const char* sub : {"records", "inputs"}) {
        std::error_code ec;
        if (!fs::is_directory(dir / sub, ec)) continue;
        for (const auto& e : fs::recursive_directory_iterator(dir / sub))
            if (e.is_regular_file()) files.push_back(fs::relative(e.path(), dir).generic_string());
    }
    std::sort(files.begin(), files.end());
    recordset::sha256 listing;
    for (const auto& f : files) listing.update(file_sha256(dir / f) + "  " + f + "\n");
    return listing.hex();
}

std::string default_operator() {
    if (const char* o = std::getenv("TRIAXCAL_OPERATOR"); o && *o) return o;
    if (const passwd* pw = getpwuid(geteuid()); pw && pw->pw_name) return pw->pw_name;
    if (const char* u = std::getenv("USER"); u && *u) return u;
    return "unknown";
}

calibration_record describe_run(const fs::path& dir, const std::string& state,
                                const std::string& operator_name) {
    const run_location where = locate_run(dir);
    const results_document doc = read_results_file(where.results_file);
    const recordset::run_metadata meta = recordset::read_metadata(where.record_set);
    calibration_record c;
    c.asset_id = doc.result.dut_id;
    c.state = state;
    c.started_utc = doc.run.started_utc.empty() ? meta.started_utc : doc.run.started_utc;
    c.finished_utc = doc.run.finished_utc.empty() ? c.started_utc : doc.run.finished_utc;
    c.method = doc.result.method;
    c.verdict = to_string(doc.result.outcome);
    c.unit = doc.result.unit;
    c.procedure_file = meta.procedure.empty() ? doc.run.procedure : meta.procedure;
    if (const auto* p = meta.input("procedure")) c.procedure_sha256 = p->sha256;
    nlohmann::json inputs = nlohmann::json::array();
    for (const auto& i : meta.inputs)
        inputs.push_back({{"role", i.role}, {"file", i.file}, {"bytes", i.bytes}, {"sha256", i.sha256}});
    c.inputs = inputs.dump();
    c.plugins = nlohmann::json{{"method", {{"id", doc.result.method}}}}.dump();
    c.bench_id = doc.run.bench_id.empty() ? meta.bench : doc.run.bench_id;
    c.instruments = nlohmann::json(meta.instruments).dump();
    c.operator_name = operator_name.empty() ? default_operator() : operator_name;
    // The environment over the whole run: the mean of the points' means, the extremes.
    nlohmann::json env = nlohmann::json::object();
    auto summarise = [&](const char* key, auto member) {
        double sum = 0, lo = 0, hi = 0;
        std::size_t n = 0;
        for (const auto& p : doc.result.points) {
            const auto& r = p.*member;
            if (!r) continue;
            lo = n == 0 ? r->min : std::min(lo, r->min);
            hi = n == 0 ? r->max : std::max(hi, r->max);
            sum += r->mean;
            ++n;
        }
        if (n > 0) env[key] = range_json(sum, n, lo, hi);
    };
    summarise("temperature_c", &calibration_point::temperature_c);
    summarise("humidity_percent", &calibration_point::humidity_percent);
    c.environment = env.dump();
    c.record_set_path = fs::absolute(where.record_set).lexically_normal().string();
    c.record_set_sha256 = record_set_sha256(where.record_set);
    c.results_path = fs::absolute(where.results_file).lexically_normal().string();
    c.results_json = read_text(where.results_file);
    c.results_sha256 = recordset::sha256_hex(c.results_json);
    c.triaxcal_version = doc.run.triaxcal_version.empty() ? meta.triaxcal_version
                                                          : doc.run.triaxcal_version;
    // An overridden traceability guard: who, when and why, from the run's own record of it.
    if (const auto* t = meta.input("traceability")) {
        const std::string text =
            recordset::read_confined(where.record_set, t->file, t->bytes,
                                     (where.record_set / "recordset.yaml").string());
        if (recordset::sha256_hex(text) != t->sha256)
            throw error((where.record_set / t->file).string() +
                        ": changed since the run wrote it (SHA-256 differs from the index)");
        if (const auto o = read_override(text, (where.record_set / t->file).string())) {
            std::string assets;
            for (const auto& a : o->assets) assets += (assets.empty() ? "" : ", ") + a;
            c.override_reason = o->reason + " (traceability guard overridden by " +
                                o->operator_name + " at " + o->utc + " for " + assets + ")";
        }
    }
    for (const auto& p : doc.result.points)
        for (int i = 0; i < 3; ++i) {
            const auto& s = p.sensitivity[i][i];
            if (!s) continue;
            calibration_point_row row;
            row.frequency_hz = p.frequency_hz;
            row.axis = i;
            row.sensitivity = *s;
            if (p.uncertainty && p.uncertainty->main[i]) {
                row.expanded_relative = p.uncertainty->main[i]->expanded_relative;
                row.coverage_factor = p.uncertainty->main[i]->coverage_factor;
            }
            row.phase_deg = p.phase_deg[i][i];
            if (p.uncertainty && p.uncertainty->phase[i])
                row.phase_expanded_deg = p.uncertainty->phase[i]->expanded_deg;
            c.points.push_back(row);
        }
    if (c.points.empty())
        throw error(where.results_file.string() + ": no main sensitivity to record");
    return c;
}

long long record_calibration(store::database& db, const calibration_record& c,
                             const std::function<void()>& before_commit) {
    return record_calibration_then(db, c, [&](long long) {
        if (before_commit) before_commit();
    });
}

std::optional<long long> calibration_with_results(store::database& db,
                                                  const std::string& results_sha256) {
    return store::guarded(db, "looking up a calibration", [&]() -> std::optional<long long> {
        long long existing = 0;
        soci::indicator ind = soci::i_null;
        db.session() << "SELECT id FROM calibrations WHERE results_sha256 = :h",
            soci::use(results_sha256), soci::into(existing, ind);
        if (ind == soci::i_null || !db.session().got_data()) return std::nullopt;
        return existing;
    });
}

long long record_calibration_then(store::database& db, const calibration_record& c,
                                  const std::function<void(long long)>& before_commit) {
    if (c.state != "as-found" && c.state != "as-left")
        throw error("calibration state must be as-found or as-left, got \"" + c.state + "\"");
    const asset a = require_asset(db, c.asset_id);
    if (a.retired)
        throw error("asset " + a.id + " is retired (" + a.retired_utc + "): nothing recorded");
    return store::guarded(db, "recording a calibration of " + c.asset_id, [&] {
        store::transaction t(db);
        long long existing = 0;
        soci::indicator existing_ind = soci::i_null;
        db.session() << "SELECT id FROM calibrations WHERE results_sha256 = :h",
            soci::use(c.results_sha256), soci::into(existing, existing_ind);
        if (existing_ind != soci::i_null && db.session().got_data())
            throw error("these results (" + c.results_path + ") are recorded already, as calibration " +
                        std::to_string(existing) + "; nothing recorded");
        const std::string recorded = store::now_utc();
        std::string procedure_sha = c.procedure_sha256, override_reason = c.override_reason;
        soci::indicator sha_ind = procedure_sha.empty() ? soci::i_null : soci::i_ok;
        soci::indicator override_ind = override_reason.empty() ? soci::i_null : soci::i_ok;
        long long id = 0;
        db.session() << "INSERT INTO calibrations (asset_id, state, started_utc, finished_utc, "
                        "recorded_utc, method, verdict, unit, procedure_file, procedure_sha256, "
                        "inputs, plugins, bench_id, instruments, operator_name, environment, "
                        "record_set_path, record_set_sha256, results_path, results_sha256, "
                        "results_json, triaxcal_version, override_reason) VALUES (:asset, :state, "
                        ":started, :finished, :recorded, :method, :verdict, :unit, :procedure, "
                        ":procedure_sha, :inputs, :plugins, :bench, :instruments, :operator, "
                        ":environment, :rs_path, :rs_sha, :res_path, :res_sha, :res_json, "
                        ":version, :override) RETURNING id",
            soci::use(c.asset_id), soci::use(c.state), soci::use(c.started_utc),
            soci::use(c.finished_utc), soci::use(recorded), soci::use(c.method),
            soci::use(c.verdict), soci::use(c.unit), soci::use(c.procedure_file),
            soci::use(procedure_sha, sha_ind), soci::use(c.inputs), soci::use(c.plugins),
            soci::use(c.bench_id), soci::use(c.instruments), soci::use(c.operator_name),
            soci::use(c.environment), soci::use(c.record_set_path),
            soci::use(c.record_set_sha256), soci::use(c.results_path),
            soci::use(c.results_sha256), soci::use(c.results_json),
            soci::use(c.triaxcal_version), soci::use(override_reason, override_ind),
            soci::into(id);
        // One prepared statement for every point.
        double frequency = 0, sensitivity = 0, u = 0, k = 0, phase = 0, phase_u = 0;
        int axis = 0;
        soci::indicator u_ind, k_ind, phase_ind, phase_u_ind;
        soci::statement st =
            (db.session().prepare << "INSERT INTO calibration_points (calibration_id, "
                                     "frequency_hz, axis, sensitivity, expanded_relative, "
                                     "coverage_factor, phase_deg, phase_expanded_deg) VALUES "
                                     "(:id, :f, :axis, :s, :u, :k, :phase, :phase_u)",
             soci::use(id), soci::use(frequency), soci::use(axis), soci::use(sensitivity),
             soci::use(u, u_ind), soci::use(k, k_ind), soci::use(phase, phase_ind),
             soci::use(phase_u, phase_u_ind));
        for (const auto& p : c.points) {
            frequency = p.frequency_hz;
            axis = p.axis;
            sensitivity = p.sensitivity;
            const nullable nu(p.expanded_relative), nk(p.coverage_factor), np(p.phase_deg),
                npu(p.phase_expanded_deg);
            u = nu.value, u_ind = nu.ind, k = nk.value, k_ind = nk.ind;
            phase = np.value, phase_ind = np.ind, phase_u = npu.value, phase_u_ind = npu.ind;
            st.execute(true);
        }
        // The asset's next due date (and an in-use reference's), in the same transaction.
        schedule_after_calibration(db, c);
        if (before_commit) before_commit(id);
        t.commit();
        return id;
    });
}

std::vector<calibration_record> calibrations_of(store::database& db, const std::string& asset_id,
                                                bool with_results) {
    return store::guarded(db, "reading the calibrations of " + asset_id, [&] {
        std::vector<calibration_record> out;
        soci::rowset<soci::row> rows =
            (db.session().prepare
                 << std::string("SELECT id, state, certificate_number, started_utc, finished_utc, "
                                "recorded_utc, method, verdict, unit, bench_id, operator_name, "
                                "record_set_path, record_set_sha256, results_path, "
                                "results_sha256, ") +
                        (with_results ? "results_json" : "CAST('' AS TEXT)") + ", override_reason" +
                        " FROM calibrations WHERE asset_id = :a ORDER BY finished_utc, id",
             soci::use(asset_id));
        using store::column_text;
        for (const auto& r : rows) {
            calibration_record c;
            c.id = store::column_integer(r, 0);
            c.asset_id = asset_id;
            c.state = column_text(r, 1);
            c.certificate_number = column_text(r, 2);
            c.started_utc = column_text(r, 3);
            c.finished_utc = column_text(r, 4);
            c.recorded_utc = column_text(r, 5);
            c.method = column_text(r, 6);
            c.verdict = column_text(r, 7);
            c.unit = column_text(r, 8);
            c.bench_id = column_text(r, 9);
            c.operator_name = column_text(r, 10);
            c.record_set_path = column_text(r, 11);
            c.record_set_sha256 = column_text(r, 12);
            c.results_path = column_text(r, 13);
            c.results_sha256 = column_text(r, 14);
            c.results_json = column_text(r, 15);
            c.override_reason = column_text(r, 16);
            out.push_back(std::move(c));
        }
        for (auto& c : out) {
            soci::rowset<soci::row> points =
                (db.session().prepare
                     << "SELECT frequency_hz, axis, sensitivity, expanded_relative, "
                        "coverage_factor, phase_deg, phase_expanded_deg FROM calibration_points "
                        "WHERE calibration_id = :id ORDER BY frequency_hz, axis",
                 soci::use(c.id));
            for (const auto& r : points) {
                calibration_point_row p;
                p.frequency_hz = store::column_real(r, 0).value_or(0);
                p.axis = static_cast<int>(store::column_integer(r, 1));
                p.sensitivity = store::column_real(r, 2).value_or(0);
                p.expanded_relative = store::column_real(r, 3);
                p.coverage_factor = store::column_real(r, 4);
                p.phase_deg = store::column_real(r, 5);
                p.phase_expanded_deg = store::column_real(r, 6);
                c.points.push_back(p);
            }
        }
        return out;
    });
}

std::string issue_certificate_number(store::database& db, const std::string& bench_id,
                                     long long calibration_id) {
    return store::guarded(db, "issuing a certificate number", [&] {
        store::transaction t(db);
        // The row is inserted under a unique placeholder, then named after its serial: the
        // serial is the store's own sequence, so two benches never get the same number.
        std::random_device rd;
        const std::string placeholder =
            "pending-" + std::to_string(rd()) + "-" + std::to_string(rd()) + "-" +
            std::to_string(static_cast<long long>(getpid()));
        const std::string now = store::now_utc();
        long long serial = 0;
        long long cal = calibration_id;
        soci::indicator cal_ind = calibration_id > 0 ? soci::i_ok : soci::i_null;
        db.session() << "INSERT INTO certificate_numbers (number, bench_id, calibration_id, "
                        "issued_utc) VALUES (:n, :b, :c, :t) RETURNING serial",
            soci::use(placeholder), soci::use(bench_id), soci::use(cal, cal_ind), soci::use(now),
            soci::into(serial);
        char digits[32];
        std::snprintf(digits, sizeof digits, "%06lld", serial);
        const std::string number = "TXC-" + now.substr(0, 4) + "-" + digits;
        db.session() << "UPDATE certificate_numbers SET number = :n WHERE serial = :s",
            soci::use(number), soci::use(serial);
        if (calibration_id > 0) {
            soci::statement st = (db.session().prepare
                                      << "UPDATE calibrations SET certificate_number = :n "
                                         "WHERE id = :id AND certificate_number IS NULL",
                                  soci::use(number), soci::use(cal));
            st.execute(true);
            if (st.get_affected_rows() != 1)
                throw error("calibration " + std::to_string(calibration_id) +
                            " does not exist or has a certificate number already");
        }
        t.commit();
        return number;
    });
}

}  // namespace triaxcal::lab
