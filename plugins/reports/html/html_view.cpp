// The view of the html report: plain mustache data (strings, lists, booleans) built from the
// results, so that the template holds all of the markup and the escaping.
#include "html_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <kainjow/mustache.hpp>
#include <set>

#include "gum_rounding.hpp"
#include "html_template.hpp"
#include "plot.hpp"
#include "records.hpp"
#include "report_text.hpp"
#include "result_plots.hpp"
#include "triaxcal/error.hpp"
#include "triaxcal/signal.hpp"

namespace triaxcal::html {
namespace {

namespace ms = kainjow::mustache;
namespace rs = report_support;
namespace fs = std::filesystem;

constexpr double figure_width = 960;

std::string percent(double fraction) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", 100 * fraction);
    return buf;
}

ms::data text_list(const std::vector<std::string>& items) {
    ms::data l{ms::data::type::list};
    for (const auto& s : items) l.push_back(ms::data{s});
    return l;
}

std::string limits_text(const std::optional<double>& lo, const std::optional<double>& hi) {
    if (lo && hi) return "[" + rs::plain_text(*lo) + ", " + rs::plain_text(*hi) + "]";
    if (lo) return "≥ " + rs::plain_text(*lo);
    if (hi) return "≤ " + rs::plain_text(*hi);
    return "—";
}

ms::data decision_view(const calibration_result& r) {
    ms::data d;
    d.set("rule", r.decision->rule);
    if (r.decision->rule == "guarded-acceptance")
        d.set("guard", rs::significant(r.decision->guard_factor, 3));
    d.set("statement", r.decision->statement);
    ms::data checks{ms::data::type::list};
    for (const auto& c : r.conformity) {
        ms::data row;
        row.set("frequency", rs::plain_text(c.frequency_hz));
        row.set("quantity", c.quantity);
        const rs::stated_text t = rs::state({c.value, c.expanded, c.coverage_factor});
        row.set("value", t.value);
        row.set("U", t.expanded);
        row.set("k", t.coverage_factor);
        row.set("unit", rs::display_unit(c.unit));
        row.set("tolerance", limits_text(c.lower, c.upper));
        row.set("acceptance", limits_text(c.accept_lower, c.accept_upper));
        row.set("pc", rs::probability_text(c.probability_of_conformity));
        row.set("verdict", rs::verdict_text(c.outcome));
        row.set("verdict_class", rs::verdict_class(c.outcome));
        checks.push_back(row);
    }
    d.set("checks", checks);
    return d;
}

ms::data main_rows(const calibration_result& r) {
    ms::data rows{ms::data::type::list};
    for (const auto& p : r.points)
        for (int i = 0; i < 3; ++i) {
            const auto s = rs::main_sensitivity(p, i);
            const auto ph = rs::main_phase(p, i);
            if (!s && !ph) continue;
            ms::data row;
            row.set("frequency", rs::plain_text(p.frequency_hz));
            row.set("axis", std::string("S_") + rs::axis_name(i) + rs::axis_name(i));
            const rs::stated_text st = s ? rs::state(*s) : rs::stated_text{"—", "—", "—"};
            row.set("value", st.value);
            row.set("U", st.expanded);
            row.set("k", st.coverage_factor);
            const rs::stated_text pt = ph ? rs::state(*ph, 3) : rs::stated_text{"—", "—", "—"};
            row.set("phase", pt.value);
            row.set("phase_U", pt.expanded);
            row.set("phase_k", pt.coverage_factor);
            row.set("temperature", rs::environment_text(p.temperature_c, 2));
            row.set("humidity", rs::environment_text(p.humidity_percent, 1));
            rows.push_back(row);
        }
    return rows;
}

ms::data matrices(const calibration_result& r) {
    ms::data list{ms::data::type::list};
    for (const auto& p : r.points) {
        ms::data m;
        m.set("frequency", rs::plain_text(p.frequency_hz));
        ms::data rows{ms::data::type::list};
        for (int i = 0; i < 3; ++i) {
            ms::data row;
            row.set("axis", std::string("output ") + rs::axis_name(i));
            ms::data cells{ms::data::type::list};
            for (int j = 0; j < 3; ++j) {
                ms::data cell;
                const auto e = rs::entry(p, i, j);
                if (!e) {
                    cell.set("text", "—");
                } else {
                    const rs::stated_text t = rs::state(*e);
                    cell.set("text", e->expanded ? t.value + " ± " + t.expanded +
                                                       " (k = " + t.coverage_factor + ")"
                                                 : t.value);
                }
                cells.push_back(cell);
            }
            row.set("cells", cells);
            rows.push_back(row);
        }
        m.set("rows", rows);
        list.push_back(m);
    }
    return list;
}

ms::data budgets(const calibration_result& r) {
    ms::data list{ms::data::type::list};
    bool first = true;
    for (const auto& p : r.points) {
        if (!p.uncertainty) continue;
        const point_uncertainty& u = *p.uncertainty;
        ms::data b;
        b.set("frequency", rs::plain_text(p.frequency_hz));
        b.set("open", first);
        first = false;
        ms::data rows{ms::data::type::list};
        for (const auto& row : u.budget) {
            ms::data v;
            v.set("source", row.source);
            v.set("evaluation", row.evaluation);
            v.set("distribution", row.distribution);
            v.set("divisor", rs::significant(row.divisor, 4));
            v.set("dof", rs::dof_text(row.dof));
            v.set("note", row.note);
            ms::data axes{ms::data::type::list};
            for (int i = 0; i < 3; ++i) {
                ms::data a;
                if (row.axes[i]) {
                    a.set("c", rs::significant(row.axes[i]->sensitivity_coefficient, 3));
                    a.set("cu", percent(row.axes[i]->relative_standard));
                } else {
                    a.set("c", "—");
                    a.set("cu", "—");
                }
                axes.push_back(a);
            }
            v.set("axes", axes);
            rows.push_back(v);
        }
        b.set("rows", rows);
        ms::data totals{ms::data::type::list};
        const char* labels[] = {"combined standard uncertainty u_c / %",
                                "effective degrees of freedom ν_eff", "coverage factor k",
                                "expanded uncertainty U = k·u_c / %"};
        for (int t = 0; t < 4; ++t) {
            ms::data total;
            total.set("label", labels[t]);
            ms::data axes{ms::data::type::list};
            for (int i = 0; i < 3; ++i) {
                ms::data a;
                const auto& m = u.main[i];
                std::string text = "—";
                if (m) {
                    if (t == 0) text = percent(m->relative_standard);
                    if (t == 1) text = rs::dof_text(m->effective_dof);
                    if (t == 2) text = rs::coverage_factor_text(m->coverage_factor);
                    if (t == 3) text = percent(m->expanded_relative);
                }
                a.set("text", text);
                axes.push_back(a);
            }
            total.set("axes", axes);
            totals.push_back(total);
        }
        b.set("totals", totals);
        std::vector<std::string> notes = u.notes;
        if (std::isfinite(u.coverage_probability))
            notes.insert(notes.begin(),
                         "coverage probability " + rs::significant(u.coverage_probability, 4));
        else
            notes.insert(notes.begin(),
                         "a fixed coverage factor was used (no coverage probability stated)");
        b.set("budget_notes", text_list(notes));
        list.push_back(b);
    }
    return list;
}

ms::data figure_entry(const plot::figure& f, double height, const std::string& id) {
    ms::data d;
    d.set("id", id);
    d.set("svg", plot::to_svg(f, figure_width, height, id + "-"));
    return d;
}

/// The records the `records` setting selects, as (index entry) in index order.
std::vector<rs::record_entry> selected_records(const rs::record_index& index,
                                               const std::string& choice) {
    std::vector<rs::record_entry> out;
    if (choice == "none" || index.records.empty()) return out;
    if (choice == "all") return index.records;
    if (choice == "ends" || choice == "per-frequency") {
        std::set<double> seen;
        double lo = index.records.front().frequency_hz, hi = lo;
        for (const auto& r : index.records)
            lo = std::min(lo, r.frequency_hz), hi = std::max(hi, r.frequency_hz);
        for (const auto& r : index.records) {
            if (choice == "ends" && r.frequency_hz != lo && r.frequency_hz != hi) continue;
            if (!seen.insert(r.frequency_hz).second) continue;
            out.push_back(r);
        }
        std::sort(out.begin(), out.end(),
                  [](auto& a, auto& b) { return a.frequency_hz < b.frequency_hz; });
        return out;
    }
    std::string rest = choice;
    while (!rest.empty()) {
        const auto comma = rest.find(',');
        std::string name = rest.substr(0, comma);
        rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
        name.erase(0, name.find_first_not_of(' '));
        name.erase(name.find_last_not_of(' ') + 1);
        bool found = false;
        for (const auto& r : index.records)
            if (r.file == name) out.push_back(r), found = true;
        if (!found) throw error("html: records: the record set names no record \"" + name + "\"");
    }
    return out;
}

/// Plots of the selected records of the run's directory; a note says what was plotted, or why not.
void record_figures(ms::data& section, const run_info& run, const std::string& choice, int index) {
    ms::data figs{ms::data::type::list};
    const fs::path dir(run.output_dir);
    std::error_code ec;
    if (choice == "none") {
        section.set("record_note", "No record plotted (setting records: none).");
    } else if (!fs::is_regular_file(dir / "recordset.yaml", ec)) {
        section.set("record_note",
                    "No record plotted: " + run.output_dir + " holds no record set.");
    } else {
        const rs::record_index records = rs::read_record_index(dir);
        int n = 0;
        for (const auto& e : selected_records(records, choice)) {
            const rs::record_columns c = rs::read_record(dir, e);
            // The DUT channel the mounting excites most: the one with the largest fitted amplitude.
            int best = 0;
            double amplitude = -1;
            for (int k = 0; k < 3; ++k) {
                const double a = std::abs(fit_sine_3(c.t, c.dut[k], e.frequency_hz).amplitude);
                if (a > amplitude) amplitude = a, best = k;
            }
            rs::record_trace t;
            t.title = "Record " + e.file + ": DUT " + rs::axis_name(best) + " at " +
                      rs::plain_text(e.frequency_hz) + " Hz, mounting " +
                      std::to_string(e.mounting_index + 1) + ", repeat " +
                      std::to_string(e.repeat + 1);
            t.unit = records.dut_unit;
            t.frequency_hz = e.frequency_hz;
            t.t = c.t;
            t.y = c.dut[best];
            figs.push_back(
                figure_entry(rs::record_figure(t), 480,
                             "run" + std::to_string(index) + "-record" + std::to_string(++n)));
        }
        section.set(
            "record_note",
            n == 0 ? "No record plotted: the record set lists none."
                   : "Records plotted (setting records: " + choice + "): " + std::to_string(n) +
                         ", each the DUT channel with the largest amplitude at that mounting.");
    }
    section.set("record_figures", figs);
}

ms::data section(const run_info& run, const calibration_result* r, const page_options& options,
                 int index, bool with_records, const std::string& heading) {
    ms::data s;
    s.set("index", std::to_string(index));
    if (!heading.empty()) s.set("heading", heading);
    s.set("dut", r ? r->dut_id : run.dut_id);
    s.set("method", r ? r->method : run.method);
    s.set("bench", run.bench_id);
    s.set("procedure", run.procedure);
    s.set("started", run.started_utc);
    s.set("finished", run.finished_utc.empty() ? "—" : run.finished_utc);
    s.set("seed", std::to_string(run.seed));
    s.set("unit", r ? rs::display_unit(r->unit) : "—");
    s.set("frequencies", r ? rs::frequencies_text(*r) : "none");
    const verdict v = r ? r->outcome : verdict::not_set;
    s.set("verdict", rs::verdict_text(v));
    s.set("verdict_class", rs::verdict_class(v));
    s.set("has_result", r != nullptr);
    if (!r) return s;
    s.set("notes", text_list(r->notes));
    if (r->decision) s.set("decision", decision_view(*r));
    double p = std::nan("");
    for (const auto& pt : r->points)
        if (pt.uncertainty) p = pt.uncertainty->coverage_probability;
    s.set("coverage", std::isfinite(p) ? rs::significant(p, 4) : "not stated: fixed k");
    s.set("main_rows", main_rows(*r));
    s.set("matrices", matrices(*r));
    s.set("budgets", budgets(*r));
    ms::data figs{ms::data::type::list};
    const std::string id = "run" + std::to_string(index);
    if (const auto f = rs::main_sensitivity_figure({{r->method, r}}))
        figs.push_back(figure_entry(*f, 250.0 * f->charts.size() + 30, id + "-main"));
    if (const auto f = rs::frequency_response_figure(*r))
        figs.push_back(figure_entry(*f, 560, id + "-response"));
    if (const auto f = rs::transverse_figure(*r))
        figs.push_back(figure_entry(*f, 380, id + "-transverse"));
    s.set("figures", figs);
    if (with_records) record_figures(s, run, options.records, index);
    return s;
}

std::string render(const ms::data& view) {
    ms::mustache tmpl{std::string(report_template)};
    if (!tmpl.is_valid())
        throw error("html: the page template does not parse: " + tmpl.error_message());
    std::string out = tmpl.render(view);
    if (!tmpl.is_valid()) throw error("html: cannot render the page: " + tmpl.error_message());
    return out;
}

ms::data page(const std::string& title, const std::string& version, const page_options& options) {
    ms::data v;
    v.set("title", title);
    v.set("version", version);
    v.set("written_utc", options.written_utc);
    return v;
}

}  // namespace

std::string render_run(const run_info& run, const calibration_result* result,
                       const run_state& state, const page_options& options) {
    const std::string dut = result ? result->dut_id : run.dut_id;
    const bool partial = state.status != "completed";
    ms::data v = page((partial ? "PARTIAL calibration report — " : "Calibration report — ") + dut,
                      run.triaxcal_version, options);
    if (partial) {
        ms::data p;
        p.set("status", state.status);
        p.set("reason", state.reason.empty() ? "no reason given" : state.reason);
        p.set("no_result", result == nullptr);
        v.set("partial", p);
    }
    ms::data sections{ms::data::type::list};
    sections.push_back(section(run, result, options, 1, true, ""));
    v.set("sections", sections);
    return render(v);
}

std::string render_runs(const std::vector<run_record>& runs, const page_options& options) {
    if (runs.empty()) throw error("html: no run to render");
    ms::data v = page("Calibration report — " + runs.front().result.dut_id + ": " +
                          std::to_string(runs.size()) + " runs compared",
                      runs.front().run.triaxcal_version, options);
    ms::data c;
    ms::data list{ms::data::type::list};
    std::vector<rs::labelled_result> labelled;
    std::vector<std::string> labels;
    std::vector<std::string> dut_notes;
    for (std::size_t n = 0; n < runs.size(); ++n) {
        const auto& r = runs[n];
        labels.push_back("run " + std::to_string(n + 1) + ": " + r.result.method);
        labelled.push_back({labels.back() + " (" + r.run.started_utc + ")", &r.result});
        ms::data row;
        row.set("label", labels.back());
        row.set("method", r.result.method);
        row.set("bench", r.run.bench_id);
        row.set("started", r.run.started_utc);
        row.set("verdict", rs::verdict_text(r.result.outcome));
        row.set("verdict_class", rs::verdict_class(r.result.outcome));
        row.set("output_dir", r.run.output_dir);
        list.push_back(row);
        if (r.result.dut_id != runs.front().result.dut_id)
            dut_notes.push_back("note: different DUTs: " + labels.front() + " is DUT \"" +
                                runs.front().result.dut_id + "\", " + labels.back() + " is DUT \"" +
                                r.result.dut_id + "\"");
        if (r.result.unit != runs.front().result.unit)
            throw error("html: " + r.run.output_dir + ": unit \"" + r.result.unit +
                        "\" is not the unit of " + runs.front().run.output_dir + " (\"" +
                        runs.front().result.unit + "\"): runs in different units are not compared");
    }
    c.set("runs", list);
    c.set("dut_notes", text_list(dut_notes));
    if (const auto f = rs::main_sensitivity_figure(labelled))
        c.set("main_figure", figure_entry(*f, 260.0 * f->charts.size() + 60, "compare-main"));
    // Runs of different days are a history too: each S_ii against the date of its run.
    std::vector<rs::dated_result> dated;
    for (const auto& r : runs)
        if (const auto y = rs::decimal_year(r.run.finished_utc.empty() ? r.run.started_utc
                                                                       : r.run.finished_utc))
            dated.push_back({*y, &r.result});
    if (const auto f = rs::history_figure(dated))
        c.set("history_figure", figure_entry(*f, 260.0 * f->charts.size() + 60, "compare-history"));
    ms::data en{ms::data::type::list};
    for (const auto& e : rs::normalised_errors(runs)) {
        ms::data row;
        row.set("a", labels[e.a]);
        row.set("b", labels[e.b]);
        row.set("frequency", rs::plain_text(e.frequency_hz));
        row.set("quantity", std::string("S_") + rs::axis_name(e.axis) + rs::axis_name(e.axis));
        const rs::rounded_result a = rs::round_gum(e.a_value, e.a_expanded),
                                 b = rs::round_gum(e.b_value, e.b_expanded);
        row.set("a_value", a.value);
        row.set("a_U", a.uncertainty);
        row.set("b_value", b.value);
        row.set("b_U", b.uncertainty);
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.3f", e.en);
        row.set("en", buf);
        row.set("compatible", e.en <= 1 ? "compatible" : "NOT compatible");
        row.set("class", e.en <= 1 ? "verdict-pass" : "verdict-fail");
        en.push_back(row);
    }
    c.set("en_rows", en);
    v.set("comparison", c);
    ms::data sections{ms::data::type::list};
    for (std::size_t n = 0; n < runs.size(); ++n)
        sections.push_back(section(runs[n].run, &runs[n].result, options, static_cast<int>(n + 1),
                                   false, labels[n]));
    v.set("sections", sections);
    return render(v);
}

}  // namespace triaxcal::html
