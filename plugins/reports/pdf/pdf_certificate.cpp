// The certificate's content, in the order a reader of a calibration certificate expects it:
// who and for whom, what, how, when and where, under which conditions, the results, what they
// are traceable to, what they mean against limits, who authorised them, and a clear end.
#include "pdf_certificate.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <functional>
#include <regex>

#include "gum_rounding.hpp"
#include "pdf_layout.hpp"
#include "report_text.hpp"
#include "result_plots.hpp"
#include "triaxcal/error.hpp"

namespace triaxcal::pdf {
namespace {

namespace rs = report_support;

std::string address_text(const lab::address& a) {
    std::string street = a.street;
    if (!a.street_no.empty()) street += (street.empty() ? "" : " ") + a.street_no;
    std::string city = a.post_code.empty() ? a.city : a.post_code + " " + a.city;
    std::string s = street.empty() ? city : street + ", " + city;
    if (!a.state.empty()) s += ", " + a.state;
    return s + ", " + a.country_code;
}

std::string contact_text(const lab::contact& c) {
    std::string s = c.name + "\n" + address_text(c.location) + "\n" + c.email;
    if (!c.phone.empty()) s += ", " + c.phone;
    return s;
}

std::string or_not_stated(const std::string& s) { return s.empty() ? "not stated" : s; }

std::string utc_date(const std::string& iso) {
    static const std::regex date(R"((\d{4}-\d{2}-\d{2})T.*)");
    std::smatch m;
    if (std::regex_match(iso, m, date)) return m[1].str();
    return iso;
}

std::string today_utc() {
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[16];
    std::strftime(buf, sizeof buf, "%Y-%m-%d", &tm);
    return buf;
}

std::string method_text(const std::string& id) {
    if (id == "axis-by-axis")
        return "axis-by-axis (Method 1): each axis of the accelerometer aligned with the motion in "
               "turn, "
               "compared with the reference (ISO 16063 style); main and transverse sensitivities";
    if (id == "tilted-clamp")
        return "tilted-clamp (Method 2): one inclined mounting excites the three axes at once; "
               "main "
               "sensitivities, the transverse ones carried as an uncertainty contribution";
    if (id == "matrix-lsq")
        return "matrix-lsq (Method 3): the sensitivity matrix by weighted least squares over "
               "several "
               "clamp positions; main and transverse sensitivities";
    return id;
}

std::string place_text(const std::string& where, const lab::lab_info& lab,
                       const lab::customer& cu) {
    if (where == "laboratory") return "at the laboratory, " + address_text(lab.laboratory.location);
    if (where == "customer") return "at the customer's site, " + address_text(cu.details.location);
    if (where == "laboratoryBranch") return "at a branch of the laboratory";
    if (where == "customerBranch") return "at a branch of the customer";
    return where;
}

/// Smallest and largest of a quantity over the run's points, or empty.
std::optional<observed_range> over_run(const calibration_result& r, bool temperature) {
    std::optional<observed_range> all;
    double sum = 0;
    int n = 0;
    for (const auto& p : r.points) {
        const auto& v = temperature ? p.temperature_c : p.humidity_percent;
        if (!v) continue;
        if (!all) all = *v;
        all->min = std::min(all->min, v->min);
        all->max = std::max(all->max, v->max);
        sum += v->mean;
        ++n;
    }
    if (all) all->mean = sum / n;
    return all;
}

std::string in_context(const std::string& what, double f, const std::function<std::string()>& g) {
    try {
        return g();
    } catch (const error& e) {
        throw error(what + " at " + rs::plain_text(f) + " Hz: " + e.what());
    }
}

std::string limits_text(const std::optional<double>& lo, const std::optional<double>& hi) {
    if (lo && hi) return rs::plain_text(*lo) + " to " + rs::plain_text(*hi);
    if (lo) return "≥ " + rs::plain_text(*lo);
    if (hi) return "≤ " + rs::plain_text(*hi);
    return "—";
}

}  // namespace

certificate_summary write_certificate(const std::filesystem::path& file, const run_info& run,
                                      const calibration_result& r, const lab::lab_info& lab,
                                      const certificate_options& o) {
    const lab::customer& customer = lab.find_customer(o.customer);
    const std::string number =
        o.certificate_number.empty()
            ? lab::certificate_number(lab.certificate_prefix, r.dut_id, run.started_utc)
            : o.certificate_number;
    if (r.points.empty()) throw error("the result has no calibration point");

    // Every stated main sensitivity needs its uncertainty: a certificate without U is none.
    std::vector<std::vector<std::string>> main_rows, transverse_rows;
    double coverage_probability = std::nan("");
    for (const auto& p : r.points) {
        if (p.uncertainty) coverage_probability = p.uncertainty->coverage_probability;
        for (int i = 0; i < 3; ++i) {
            const auto s = rs::main_sensitivity(p, i);
            if (!s) continue;
            const std::string name = std::string("S_") + rs::axis_name(i) + rs::axis_name(i);
            if (!std::isfinite(s->value))
                throw error(name + " at " + rs::plain_text(p.frequency_hz) +
                            " Hz: cannot state a value of " + rs::plain_text(s->value));
            if (!s->expanded)
                throw error(
                    name + " at " + rs::plain_text(p.frequency_hz) +
                    " Hz has no uncertainty evaluation: a certificate states every result with its "
                    "expanded uncertainty (give the bench a budget)");
            if (!std::isfinite(*s->expanded) || *s->expanded <= 0)
                throw error(name + " at " + rs::plain_text(p.frequency_hz) +
                            " Hz: its expanded uncertainty is " + rs::plain_text(*s->expanded) +
                            ", not a number > 0");
            rs::stated_text st, pt{"—", "—", "—"};
            const auto ph = rs::main_phase(p, i);
            in_context(name, p.frequency_hz, [&] {
                st = rs::state(*s);
                if (ph) pt = rs::state(*ph, 3);
                return std::string();
            });
            std::vector<std::string> row{rs::plain_text(p.frequency_hz), name, st.value,
                                         st.expanded, st.coverage_factor};
            row.insert(row.end(), {pt.value, pt.expanded, pt.coverage_factor});
            main_rows.push_back(row);
        }
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                if (i == j) continue;
                const auto e = rs::entry(p, i, j);
                if (!e) continue;
                const std::string name = std::string("S_") + rs::axis_name(i) + rs::axis_name(j);
                if (!e->expanded || !std::isfinite(*e->expanded) || *e->expanded <= 0)
                    throw error(name + " at " + rs::plain_text(p.frequency_hz) +
                                " Hz has no finite uncertainty evaluation: a certificate states "
                                "every result with its U");
                rs::stated_text t;
                in_context(name, p.frequency_hz, [&] {
                    t = rs::state(*e);
                    return std::string();
                });
                transverse_rows.push_back(
                    {rs::plain_text(p.frequency_hz), name, t.value, t.expanded, t.coverage_factor});
            }
    }

    document d;
    d.title("Calibration Certificate");
    d.fields({{"certificate number", number},
              {"calibration laboratory",
               contact_text(lab.laboratory) +
                   (lab.laboratory_code.empty() ? "" : "\nlaboratory code " + lab.laboratory_code)},
              {"customer", contact_text(customer.details)}});

    d.heading("Item calibrated");
    d.fields({{"item", "tri-axial accelerometer"},
              {"identification", r.dut_id},
              {"manufacturer", or_not_stated(o.dut_manufacturer)},
              {"model", or_not_stated(o.dut_model)},
              {"serial number", or_not_stated(o.dut_serial)},
              {"condition at receipt", or_not_stated(o.item_condition)}});

    d.heading("Calibration");
    const std::string started = utc_date(run.started_utc);
    const std::string finished = run.finished_utc.empty() ? started : utc_date(run.finished_utc);
    d.fields({{"method", method_text(r.method)},
              {"procedure", run.procedure},
              {"bench", run.bench_id},
              {"date of receipt", or_not_stated(o.date_of_receipt)},
              {"date of calibration", started == finished ? started : started + " to " + finished},
              {"date of issue", o.issue_date.empty() ? today_utc() : o.issue_date},
              {"place of calibration", place_text(o.performance_location, lab, customer)},
              {"software", "triaxcal " + run.triaxcal_version}});

    d.heading("Environmental conditions");
    const auto t = over_run(r, true), h = over_run(r, false);
    d.fields({{"air temperature",
               t ? rs::environment_text(t, 2) + " °C (mean, and range over the records)"
                 : "not recorded (the bench has no environment sensor)"},
              {"relative humidity",
               h ? rs::environment_text(h, 1) + " % (mean, and range over the records)"
                 : "not recorded (the bench has no environment sensor)"}});

    d.heading("Results: main sensitivities");
    d.paragraph(
        "Sensitivity S_ii of output axis i to acceleration along axis i, in " +
            rs::display_unit(r.unit) +
            ", signed by the real part of the complex sensitivity; phase relative to the reference "
            "acceleration in degrees. Excitation frequencies: " +
            rs::frequencies_text(r) + ".",
        false, true);
    d.table({{"f / Hz", 1.0, align::right},
             {"quantity", 1.1, align::center},
             {"S", 1.2, align::right},
             {"U", 1.0, align::right},
             {"k", 0.7, align::right},
             {"phase / °", 1.1, align::right},
             {"U / °", 0.9, align::right},
             {"k", 0.7, align::right}},
            main_rows);
    if (!transverse_rows.empty()) {
        d.heading("Results: transverse sensitivities");
        d.paragraph("S_ij: output axis i, acceleration along axis j (i ≠ j), in " +
                    rs::display_unit(r.unit) + ".");
        d.table({{"f / Hz", 1.0, align::right},
                 {"quantity", 1.1, align::center},
                 {"S", 1.2, align::right},
                 {"U", 1.0, align::right},
                 {"k", 0.7, align::right}},
                transverse_rows);
    }
    d.paragraph(
        std::isfinite(coverage_probability)
            ? "The reported expanded uncertainty U is the standard uncertainty multiplied by the "
              "coverage factor k, which for the effective degrees of freedom stated corresponds to "
              "a "
              "coverage probability of " +
                  rs::significant(100 * coverage_probability, 4) +
                  " %. It was evaluated according to JCGM 100:2008 (GUM). Values are rounded as "
                  "GUM "
                  "7.2.6 recommends: U to two significant digits, the value to the same decimal "
                  "place."
            : "The reported expanded uncertainty U is the standard uncertainty multiplied by the "
              "fixed coverage factor k stated. It was evaluated according to JCGM 100:2008 (GUM). "
              "Values are rounded as GUM 7.2.6 recommends: U to two significant digits, the value "
              "to the same decimal place.");
    if (const auto f = rs::main_sensitivity_figure({{r.method, &r}}))
        d.figure(*f, 170.0 * static_cast<double>(f->charts.size()) + 30);

    if (r.decision) {
        d.heading("Decision rule and statement of conformity");
        d.fields({{"decision rule", r.decision->rule == "guarded-acceptance"
                                        ? "guarded acceptance, guard band w = " +
                                              rs::significant(r.decision->guard_factor, 3) +
                                              "·U (ILAC-G8:2019, JCGM 106)"
                                    : r.decision->rule == "simple-acceptance"
                                        ? "simple acceptance (ILAC-G8:2019, JCGM 106)"
                                        : r.decision->rule},
                  {"statement", r.decision->statement},
                  {"verdict", rs::verdict_text(r.outcome)}});
        std::vector<std::vector<std::string>> rows;
        for (const auto& c : r.conformity) {
            const rs::stated_text st = rs::state({c.value, c.expanded, c.coverage_factor});
            rows.push_back(
                {rs::plain_text(c.frequency_hz), c.quantity, st.value, st.expanded,
                 limits_text(c.lower, c.upper), limits_text(c.accept_lower, c.accept_upper),
                 rs::probability_text(c.probability_of_conformity), rs::verdict_text(c.outcome)});
        }
        if (!rows.empty())
            d.table({{"f / Hz", 0.8, align::right},
                     {"quantity", 1.4, align::center},
                     {"value", 1.0, align::right},
                     {"U", 0.9, align::right},
                     {"tolerance", 1.5, align::right},
                     {"acceptance", 1.5, align::right},
                     {"p_c", 1.1, align::right},
                     {"verdict", 1.2, align::center}},
                    rows, true);
    }

    d.heading("Metrological traceability");
    const report_support::traceability_statement& ts = o.traceability;
    if (ts.standards.empty()) {
        d.paragraph("Neither the bench file of bench " + run.bench_id + " nor the lab file " +
                    lab.source +
                    " states a reference instrument of this bench: the traceability of this "
                    "calibration is not stated by this certificate.");
    } else {
        // Traceability to the SI is claimed only when every instrument's certificate is stated and
        // no instrument went unchecked by an overridden guard.
        bool all_stated = !ts.override_;
        for (const auto& s : ts.standards) all_stated = all_stated && !s.certificate.empty();
        d.paragraph(
            std::string(all_stated ? "The measurements are traceable to the SI through the "
                                     "following reference instruments of bench "
                                   : "The reference instruments of bench ") +
                run.bench_id + (ts.source == "bench file" ? ", as its bench file names them," :
                                ", as the lab file " + lab.source + " records them,") +
                " and their calibration certificates" +
                (all_stated ? ":"
                 : ts.override_ ? " (the traceability guard was overridden: see below):"
                                : " (an instrument whose certificate is not stated is listed as such):"),
            false, true);
        std::vector<std::vector<std::string>> rows;
        for (const auto& s : ts.standards) {
            std::string cert = s.certificate.empty() ? "certificate not stated" : s.certificate;
            if (!s.issued_by.empty()) cert += "\n" + s.issued_by;
            if (!s.traceable_to.empty()) cert += "\ntraceable to " + s.traceable_to;
            std::string when = s.date.empty() ? "—" : s.date;
            if (!s.due.empty()) when += "\ndue " + s.due;
            if (s.status == "overridden") when += "\nOVERRIDDEN";
            rows.push_back({s.name + "\n" + s.identification, cert, when});
        }
        d.table({{"instrument and its identification", 1.5, align::left},
                 {"its certificate, issued by", 2.2, align::left},
                 {"calibrated", 0.8, align::left}},
                rows);
    }
    if (ts.override_) {
        std::string assets;
        for (const auto& a : ts.override_->assets) assets += (assets.empty() ? "" : ", ") + a;
        const bool one = ts.override_->assets.size() == 1;
        d.paragraph("Traceability guard overridden: the run went ahead although the reference " +
                    std::string(one ? "instrument " : "instruments ") + assets +
                    (one ? " was" : " were") +
                    " not shown to be in calibration (see the table above). Overridden by " +
                    ts.override_->operator_name + " at " + ts.override_->utc + ", reason: \"" +
                    ts.override_->reason + "\".");
    }

    if (!r.notes.empty()) {
        d.heading("Remarks and deviations");
        for (const auto& n : r.notes) d.paragraph(n, true);
    }

    d.heading("Authorisation");
    d.paragraph(
        "The results relate only to the item calibrated, at the time and under the conditions of "
        "the "
        "calibration. This certificate shall not be reproduced other than in full without the "
        "written "
        "approval of the issuing laboratory.",
        false, true);
    std::vector<std::vector<std::string>> blocks;
    for (const auto& p : lab.responsible_persons)
        blocks.push_back({p.name, p.role, p.main_signer ? "authorising signatory" : "",
                          "date: " + (o.issue_date.empty() ? today_utc() : o.issue_date)});
    d.signatures(blocks, "— End of certificate " + number + " —");

    page_frame frame;
    frame.header_left =
        lab.laboratory.name + (lab.laboratory_code.empty() ? "" : "\n" + lab.laboratory_code);
    frame.header_right = "Calibration Certificate";
    frame.header_sub = "No. " + number;
    frame.footer =
        "This certificate shall not be reproduced other than in full without the written approval "
        "of " +
        lab.laboratory.name + ".";
    certificate_summary out;
    out.number = number;
    out.pages = d.write(file, frame);
    return out;
}

}  // namespace triaxcal::pdf
