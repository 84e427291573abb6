#include "sequencer/report_runs.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <iostream>

#include "recordset/confined_file.hpp"
#include "recordset/recordset_io.hpp"
#include "recordset/sha256.hpp"
#include "sequencer/offline_analysis.hpp"
#include "sequencer/report_bus.hpp"
#include "sequencer/run.hpp"
#include "triaxcal/error.hpp"
#include "triaxcal/results_json.hpp"

namespace triaxcal::sequencer {

namespace fs = std::filesystem;

std::vector<run_record> read_runs(const std::vector<fs::path>& dirs) {
    std::vector<run_record> runs;
    for (const fs::path& dir : dirs) {
        if (!fs::is_regular_file(dir / "recordset.yaml"))
            throw report_request_error("DIR", dir.string() + ": not a run directory (no recordset.yaml)");
        const fs::path results = dir / "results.json";
        if (!fs::is_regular_file(results))
            throw report_request_error(
                "DIR", dir.string() + ": has no results.json" +
                           (fs::is_regular_file(dir / "results-partial.json")
                                ? ": the run did not complete (results-partial.json); its partial "
                                  "result is not reported"
                                : std::string(" (analyze it first: triaxcal analyze DIR)")));
        results_document d = read_results_file(results);
        // The record set says where the run's files are; the results say what it found.
        const recordset::run_metadata meta = recordset::read_metadata(dir);
        if (d.run.started_utc.empty()) d.run.started_utc = meta.started_utc;
        runs.push_back({std::move(d.run), std::move(d.result)});
    }
    for (std::size_t i = 1; i < runs.size(); ++i)
        if (runs[i].result.dut_id != runs[0].result.dut_id)
            throw report_request_error(
                "DIR", "runs of different DUTs: " + dirs[0].string() + " is of " +
                           runs[0].result.dut_id + ", " + dirs[i].string() + " of " +
                           runs[i].result.dut_id + "; a report of several runs is of one DUT");
    return runs;
}

namespace {

bool takes(const registry::manifest& m, const std::string& setting) {
    return std::any_of(m.parameters.begin(), m.parameters.end(),
                       [&](const registry::parameter_spec& p) { return p.name == setting; });
}
bool takes_lab(const registry::manifest& m) { return takes(m, "lab"); }

/// The report's settings: the run's own (its recorded procedure's, when it names the format), the
/// lab file (--lab, else the copy of the bench's `lab:` the run kept), manifest defaults.
/// `dir` null: runs without a directory (results from the lab store), --lab or nothing.
parameter_map settings_for(const registry::manifest& m, const fs::path* dir, const std::string& lab) {
    YAML::Node given(YAML::NodeType::Map);
    recordset::run_metadata meta;
    if (dir) meta = recordset::read_metadata(*dir);
    if (takes_lab(m)) {
        const recordset::input_copy* copy = dir && lab.empty() ? meta.input("lab") : nullptr;
        if (!lab.empty())
            given["lab"] = fs::absolute(lab).lexically_normal().string();
        else if (copy)
            given["lab"] = fs::absolute(*dir / copy->file).lexically_normal().string();
        else
            throw report_request_error(
                "--lab", "the " + m.id + " report needs a lab file (" +
                             (dir ? dir->string() + " keeps none: its bench names no lab:"
                                  : std::string("results from the lab store keep none")) +
                             "); give --lab FILE");
    }
    // The traceability record the run kept (its reference instruments and their certificates,
    // as the guard found them when it started): the same statement as the run's own reports.
    // It is checked against the index first: a certificate never cites an edited record.
    if (dir && takes(m, "traceability"))
        if (const recordset::input_copy* copy = meta.input("traceability")) {
            const std::string text = recordset::read_confined(*dir, copy->file, copy->bytes,
                                                              (*dir / "recordset.yaml").string());
            if (recordset::sha256_hex(text) != copy->sha256)
                throw report_request_error(
                    "DIR", (*dir / copy->file).string() +
                               ": changed since the run wrote it (its SHA-256 differs from the "
                               "record set's index); no certificate cites it");
            given["traceability"] = fs::absolute(*dir / copy->file).lexically_normal().string();
        }
    parameter_map out;
    std::vector<diagnostic> diags;
    registry::check_parameters(m, given, "settings", "<command line>", out, diags);
    if (!diags.empty()) throw validation_error(diags);
    return out;
}

std::string report_ids(const registry::plugin_registry& plugins) {
    std::vector<std::string> ids;
    for (const auto& m : plugins.manifests())
        if (m.kind == "report") ids.push_back(m.id);
    std::sort(ids.begin(), ids.end());
    std::string s;
    for (const auto& id : ids) s += (s.empty() ? "" : ", ") + id;
    return s;
}

std::vector<const registry::manifest*> report_manifests(const registry::plugin_registry& plugins,
                                                       const std::vector<std::string>& formats) {
    if (formats.empty())
        throw report_request_error("--format", "give at least one --format ID (report plugins: " +
                                                   report_ids(plugins) + ")");
    std::vector<const registry::manifest*> manifests;
    for (const auto& id : formats) {
        const registry::manifest* m = plugins.find(id, "report");
        if (!m)
            throw report_request_error("--format", "no report plugin \"" + id +
                                                       "\"; the report plugins are " +
                                                       report_ids(plugins));
        manifests.push_back(m);
    }
    return manifests;
}

/// One run through on_run_start, on_result and on_run_end; several through on_runs.
void render(registry::plugin_registry& plugins, const std::vector<procedure::report_spec>& specs,
            report_outcome& o) {
    fs::create_directories(o.out_dir);
    report_bus bus(std::cerr);
    for (const auto& spec : specs) bus.add(plugins, spec);
    if (o.runs.size() == 1) {
        run_info& info = bus.info();
        info = o.runs.front().run;
        info.output_dir = o.out_dir.string();
        bus.start();
        bus.result(o.runs.front().result);
        run_end end;
        end.outcome = o.runs.front().result.outcome;
        bus.end(end);
    } else {
        std::vector<run_record> runs = o.runs;
        for (auto& run : runs) run.run.output_dir = o.out_dir.string();
        bus.runs(runs, o.out_dir.string());
    }
    o.failures = bus.failures();
}

}  // namespace

report_outcome render_run_records(registry::plugin_registry& plugins, std::vector<run_record> runs,
                                  const std::vector<std::string>& formats, const std::string& lab,
                                  const fs::path& out_dir) {
    const auto manifests = report_manifests(plugins, formats);
    if (runs.empty()) throw report_request_error("ASSET", "no results to report");
    report_outcome o;
    o.runs = std::move(runs);
    std::vector<procedure::report_spec> specs;
    for (const registry::manifest* m : manifests)
        specs.push_back({m->id, settings_for(*m, nullptr, lab), {}});
    o.out_dir = out_dir;
    render(plugins, specs, o);
    return o;
}

report_outcome render_reports(registry::plugin_registry& plugins, const report_request& r) {
    const auto manifests = report_manifests(plugins, r.formats);
    report_outcome o;
    o.runs = read_runs(r.dirs);
    for (const fs::path& dir : r.dirs) {
        std::error_code ec;
        if (!r.out_dir.empty() && fs::exists(r.out_dir) && fs::equivalent(dir, r.out_dir, ec))
            throw report_request_error("--out", r.out_dir.string() +
                                                    " is a run directory given; a report never "
                                                    "writes over a run's own files");
    }
    // Settings first (a missing lab file refuses the request before anything is written).
    std::vector<procedure::report_spec> specs;
    for (const registry::manifest* m : manifests)
        specs.push_back({m->id, settings_for(*m, &r.dirs.front(), r.lab), {}});
    o.out_dir = derived_out_dir(r.dirs.front(), r.out_dir, "reports");
    render(plugins, specs, o);
    return o;
}

}  // namespace triaxcal::sequencer
