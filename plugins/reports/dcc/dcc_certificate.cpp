// The certificate's text. Element order follows dcc.xsd 3.1.2 and SI_Format.xsd 2.1.0 (the
// schemas in docs/reports.md); validate_certificate checks the result against them.
#include "dcc_certificate.hpp"

#include <cmath>
#include <cstdio>
#include <regex>
#include <vector>

#include "dcc_numbers.hpp"
#include "triaxcal/error.hpp"
#include "xml_writer.hpp"

namespace triaxcal::dcc {
namespace {

constexpr const char* dcc_ns = "https://ptb.de/dcc";
constexpr const char* si_ns = "https://ptb.de/si";
constexpr const char* lang = "en";  // the certificate's text is English (used and mandatory)
constexpr const char* axes = "xyz";

/// <dcc:NAME><dcc:content lang="en">text</dcc:content></dcc:NAME> (dcc:textType, richContentType)
void text_element(xml_writer& w, const char* name, const std::vector<std::string>& lines) {
    w.start("dcc", name);
    for (const auto& line : lines) {
        w.start("dcc", "content");
        w.attribute("lang", lang);
        w.text(line);
        w.end();
    }
    w.end();
}
void text_element(xml_writer& w, const char* name, const std::string& line) {
    text_element(w, name, std::vector<std::string>{line});
}

void location(xml_writer& w, const lab::address& a) {
    w.start("dcc", "location");
    if (!a.street.empty()) w.element("dcc", "street", a.street);
    if (!a.street_no.empty()) w.element("dcc", "streetNo", a.street_no);
    if (!a.post_code.empty()) w.element("dcc", "postCode", a.post_code);
    w.element("dcc", "city", a.city);
    if (!a.state.empty()) w.element("dcc", "state", a.state);
    w.element("dcc", "countryCode", a.country_code);
    w.end();
}

/// dcc:contactType: name, eMail, phone, location.
void contact(xml_writer& w, const char* element, const lab::contact& c) {
    w.start("dcc", element);
    text_element(w, "name", c.name);
    w.element("dcc", "eMail", c.email);
    if (!c.phone.empty()) w.element("dcc", "phone", c.phone);
    location(w, c.location);
    w.end();
}

struct utc_time {
    std::string date;     ///< yyyy-mm-dd
    std::string compact;  ///< yyyymmddThhmmssZ
};

utc_time parse_utc(const std::string& started_utc) {
    static const std::regex iso(R"((\d{4})-(\d{2})-(\d{2})T(\d{2}):(\d{2}):(\d{2})(\.\d+)?Z)");
    std::smatch m;
    if (!std::regex_match(started_utc, m, iso))
        throw error("dcc: the run's time \"" + started_utc +
                    "\" is not an ISO 8601 UTC time (yyyy-mm-ddThh:mm:ssZ)");
    return {m[1].str() + "-" + m[2].str() + "-" + m[3].str(),
            m[1].str() + m[2].str() + m[3].str() + "T" + m[4].str() + m[5].str() + m[6].str() + "Z"};
}

std::string frequency_label(double f) { return decimal_text(f, "frequency") + " Hz"; }

/// The statement of conformity (when limits were given): the decision rule's guide, the one for
/// the probability of conformity, the statement and each checked quantity, and the verdict as
/// dcc:conformity (an inconclusive verdict has no conformity status in DCC 3.1.2: none is written).
void statements(xml_writer& w, const calibration_result& r) {
    if (!r.decision) return;
    w.start("dcc", "statements");
    w.start("dcc", "statement");
    w.element("dcc", "norm", "ILAC-G8:09/2019");
    w.element("dcc", "reference", "JCGM 106:2012");
    std::vector<std::string> lines{r.decision->statement};
    for (const conformity_check& c : r.conformity) {
        std::string line = c.quantity + " at " + frequency_label(c.frequency_hz) + ": " +
                           to_string(c.outcome);
        if (std::isfinite(c.probability_of_conformity)) {
            char buf[48];
            std::snprintf(buf, sizeof buf, ", p_c = %.4g", c.probability_of_conformity);
            line += buf;
        }
        lines.push_back(line);
    }
    text_element(w, "declaration", lines);
    const char* status = r.outcome == verdict::pass               ? "pass"
                         : r.outcome == verdict::conditional_pass ? "conditionalPass"
                         : r.outcome == verdict::conditional_fail ? "conditionalFail"
                         : r.outcome == verdict::fail             ? "fail"
                                                                  : nullptr;
    if (status) w.element("dcc", "conformity", status);
    w.end();
    w.end();
}

void administrative_data(xml_writer& w, const run_info& run, const calibration_result& r,
                         const lab::lab_info& lab, const certificate_options& o) {
    const utc_time started = parse_utc(run.started_utc);
    const std::string number = o.certificate_number.empty()
                                   ? certificate_number(lab.certificate_prefix, r.dut_id, run.started_utc)
                                   : o.certificate_number;
    w.start("dcc", "administrativeData");

    w.start("dcc", "dccSoftware");
    w.start("dcc", "software");
    text_element(w, "name", "triaxcal");
    w.element("dcc", "release", run.triaxcal_version);
    w.element("dcc", "type", "application");
    text_element(w, "description",
                 "Calibration of tri-axial accelerometers on low-frequency vibration benches; "
                 "certificate written by its report plugin dcc");
    w.end();
    w.end();

    w.start("dcc", "coreData");
    w.element("dcc", "countryCodeISO3166_1", lab.laboratory.location.country_code);
    w.element("dcc", "usedLangCodeISO639_1", lang);
    w.element("dcc", "mandatoryLangCodeISO639_1", lang);
    w.element("dcc", "uniqueIdentifier", number);
    // The end of the measurement (run_info::finished_utc); a run read back from a results file
    // that does not record it (triaxcal-results/3) ends, for the certificate, on its start date.
    w.element("dcc", "beginPerformanceDate", started.date);
    w.element("dcc", "endPerformanceDate",
              run.finished_utc.empty() ? started.date : parse_utc(run.finished_utc).date);
    w.element("dcc", "performanceLocation", o.performance_location);
    w.end();

    w.start("dcc", "items");
    w.start("dcc", "item");
    text_element(w, "name", "Tri-axial accelerometer");
    text_element(w, "description", "Device under test " + r.dut_id + " of run " + run.procedure);
    w.start("dcc", "manufacturer");
    text_element(w, "name", o.dut_manufacturer.empty() ? "not stated" : o.dut_manufacturer);
    w.end();
    if (!o.dut_model.empty()) w.element("dcc", "model", o.dut_model);
    w.start("dcc", "identifications");
    w.start("dcc", "identification");
    w.element("dcc", "issuer", "calibrationLaboratory");
    w.element("dcc", "value", r.dut_id);
    text_element(w, "name", "DUT identity in the calibration records");
    w.end();
    if (!o.dut_serial.empty()) {
        w.start("dcc", "identification");
        w.element("dcc", "issuer", "manufacturer");
        w.element("dcc", "value", o.dut_serial);
        text_element(w, "name", "Serial number");
        w.end();
    }
    w.end();
    w.end();
    w.end();

    w.start("dcc", "calibrationLaboratory");
    if (!lab.laboratory_code.empty()) w.element("dcc", "calibrationLaboratoryCode", lab.laboratory_code);
    contact(w, "contact", lab.laboratory);
    w.end();

    w.start("dcc", "respPersons");
    for (const auto& p : lab.responsible_persons) {
        w.start("dcc", "respPerson");
        w.start("dcc", "person");
        text_element(w, "name", p.name);
        w.end();
        w.element("dcc", "role", p.role);
        if (p.main_signer) w.element("dcc", "mainSigner", "true");
        w.end();
    }
    w.end();

    contact(w, "customer", lab.find_customer(o.customer).details);
    statements(w, r);
    w.end();
}


/// The expanded uncertainties of one list's values: si:expandedUncXMLList.
struct list_uncertainty {
    std::vector<std::string> expanded, k, p;
};

/// One entry's points that share what is stated of them (uncertainty, phase, the phase's
/// uncertainty): one dcc:list.
struct point_group {
    bool with_uncertainty = false;
    bool with_phase = false;
    bool with_phase_uncertainty = false;
    std::vector<std::string> frequency, magnitude, phase;
    list_uncertainty magnitude_uncertainty, phase_uncertainty;
};

/// The points at which entry (i, j) is determined, grouped; empty when it never is.
std::vector<point_group> entry_groups(const calibration_result& r, int i, int j) {
    std::vector<point_group> groups;
    const std::string name = std::string("S_") + axes[i] + axes[j];
    for (std::size_t n = 0; n < r.points.size(); ++n) {
        const calibration_point& pt = r.points[n];
        if (!std::isfinite(pt.frequency_hz))
            throw error("dcc: the frequency of point " + std::to_string(n + 1) + " is " +
                        (std::isnan(pt.frequency_hz) ? "NaN" : "infinite") + "; no certificate written");
        const std::optional<double>& s = pt.sensitivity[i][j];
        if (!s) continue;
        const std::string at = name + " at " + frequency_label(pt.frequency_hz);
        std::optional<double> u_expanded, k, phase_expanded, phase_k;
        double p = 0;
        if (pt.uncertainty) {
            const point_uncertainty& u = *pt.uncertainty;
            if (i == j && u.main[i]) {
                u_expanded = u.main[i]->expanded_relative * std::fabs(*s);
                k = u.main[i]->coverage_factor;
                if (u.phase[i] && pt.phase_deg[i][j]) {
                    phase_expanded = u.phase[i]->expanded_deg;
                    phase_k = u.phase[i]->coverage_factor;
                }
            } else if (i != j && u.transverse[i][j]) {
                u_expanded = u.transverse[i][j]->expanded;
                k = u.transverse[i][j]->coverage_factor;
            }
            p = u.coverage_probability;
        }
        const bool with_unc = u_expanded.has_value(), with_phase = pt.phase_deg[i][j].has_value();
        const bool with_phase_unc = with_phase && phase_expanded.has_value();
        point_group* g = nullptr;
        for (auto& candidate : groups)
            if (candidate.with_uncertainty == with_unc && candidate.with_phase == with_phase &&
                candidate.with_phase_uncertainty == with_phase_unc)
                g = &candidate;
        if (!g) {
            groups.push_back(point_group{});
            g = &groups.back();
            g->with_uncertainty = with_unc;
            g->with_phase = with_phase;
            g->with_phase_uncertainty = with_phase_unc;
        }
        g->frequency.push_back(decimal_text(pt.frequency_hz, "frequency of point " + std::to_string(n + 1)));
        g->magnitude.push_back(decimal_text(*s, at + ": sensitivity"));
        if (with_phase) g->phase.push_back(decimal_text(*pt.phase_deg[i][j], at + ": phase"));
        if (with_unc) {
            list_uncertainty& l = g->magnitude_uncertainty;
            l.expanded.push_back(uncertainty_text(*u_expanded, at + ": expanded uncertainty"));
            l.k.push_back(coverage_factor_text(*k, at + ": coverage factor"));
            l.p.push_back(coverage_probability_text(p, at + ": coverage probability"));
        }
        if (with_phase_unc) {
            list_uncertainty& l = g->phase_uncertainty;
            l.expanded.push_back(uncertainty_text(*phase_expanded, at + ": phase expanded uncertainty"));
            l.k.push_back(coverage_factor_text(*phase_k, at + ": phase coverage factor"));
            l.p.push_back(coverage_probability_text(p, at + ": coverage probability"));
        }
    }
    return groups;
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& item : v) s += (s.empty() ? "" : " ") + item;
    return s;
}

void real_list_quantity(xml_writer& w, const char* ref_type, const std::string& name,
                        const std::vector<std::string>& values, const std::string& unit,
                        const list_uncertainty* uncertainty) {
    w.start("dcc", "quantity");
    w.attribute("refType", ref_type);
    text_element(w, "name", name);
    w.start("si", "realListXMLList");
    w.element("si", "valueXMLList", joined(values));
    w.element("si", "unitXMLList", unit);  // one unit for every value of the list
    if (uncertainty) {
        w.start("si", "expandedUncXMLList");
        w.element("si", "uncertaintyXMLList", joined(uncertainty->expanded));
        w.element("si", "coverageFactorXMLList", joined(uncertainty->k));
        w.element("si", "coverageProbabilityXMLList", joined(uncertainty->p));
        w.end();
    }
    w.end();
    w.end();
}

std::string method_reference(const std::string& method) {
    if (method == "axis-by-axis" || method == "tilted-clamp" || method == "matrix-lsq")
        return "G. D'Emilia, A. Gaspari, E. Natale, Evaluation of aspects affecting measurement of "
               "three-axis accelerometers, J. Sens. Sens. Syst. 7, 2018";
    return {};
}

/// The traceability statement: each reference instrument with its own certificate
/// (dcc:measuringEquipments; the certificate is stated in words, its hash not being known).
void measuring_equipments(xml_writer& w, const run_info& run,
                          const report_support::traceability_statement& t) {
    if (t.standards.empty()) return;
    w.start("dcc", "measuringEquipments");
    text_element(w, "name", "Reference instruments of bench " + run.bench_id +
                                " (metrological traceability)");
    std::vector<std::string> about{
        "The reference instruments of bench " + run.bench_id +
        (t.source == "bench file" ? ", as its bench file names them," : ", as the lab file records them,") +
        " and their own calibration certificates."};
    if (t.override_) {
        std::string assets;
        for (const auto& a : t.override_->assets) assets += (assets.empty() ? "" : ", ") + a;
        about.push_back("Traceability guard overridden: the run went ahead although " + assets +
                        (t.override_->assets.size() == 1 ? " was" : " were") +
                        " not shown to be in calibration. Overridden by " +
                        t.override_->operator_name + " at " + t.override_->utc + ", reason: \"" +
                        t.override_->reason + "\".");
    }
    text_element(w, "description", about);
    for (const auto& s : t.standards) {
        w.start("dcc", "measuringEquipment");
        text_element(w, "name", s.name);
        std::vector<std::string> lines;
        lines.push_back(s.certificate.empty()
                            ? std::string("Calibration certificate: not stated.")
                            : "Calibration certificate " + s.certificate +
                                  (s.issued_by.empty() ? "" : ", issued by " + s.issued_by) +
                                  (s.date.empty() ? "" : ", of " + s.date) +
                                  (s.traceable_to.empty() ? "" : ", traceable to " + s.traceable_to) +
                                  ".");
        if (!s.due.empty()) lines.push_back("Due for calibration: " + s.due + ".");
        if (!s.status.empty()) lines.push_back("Traceability guard: " + s.status + ".");
        text_element(w, "description", lines);
        w.start("dcc", "identifications");
        w.start("dcc", "identification");
        w.element("dcc", "issuer", "calibrationLaboratory");
        w.element("dcc", "value", s.identification);
        text_element(w, "name", s.role.empty() ? std::string("Identification") : "Bench role " + s.role);
        w.end();
        w.end();
        w.end();
    }
    w.end();
}

void measurement_results(xml_writer& w, const run_info& run, const calibration_result& r,
                         const std::string& unit,
                         const report_support::traceability_statement& traceability) {
    w.start("dcc", "measurementResults");
    w.start("dcc", "measurementResult");
    text_element(w, "name", "Frequency response of the sensitivity matrix");
    std::vector<std::string> description{
        "S_ij is the output along DUT axis i per acceleration along DUT axis j (" + r.unit +
            "): the modulus of the complex sensitivity signed by its real part, with its phase "
            "relative to the reference acceleration in (-90, 90] degrees. Expanded uncertainties "
            "are U = k u_c with coverage factor k and coverage probability p per frequency, for "
            "the phase of a main sensitivity in degrees; "
            "entries the method does not determine are not stated, and points without an "
            "uncertainty evaluation are listed apart, without one.",
        std::string("Verdict against the procedure's limits: ") + to_string(r.outcome) + "."};
    for (const auto& note : r.notes) description.push_back(note);
    text_element(w, "description", description);
    w.start("dcc", "usedMethods");
    w.start("dcc", "usedMethod");
    text_element(w, "name", r.method);
    text_element(w, "description", "triaxcal method plugin " + r.method + ", procedure " + run.procedure);
    if (const std::string ref = method_reference(r.method); !ref.empty()) w.element("dcc", "reference", ref);
    w.end();
    w.end();
    measuring_equipments(w, run, traceability);

    w.start("dcc", "results");
    int written = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const std::vector<point_group> groups = entry_groups(r, i, j);
            if (groups.empty()) continue;
            const std::string name = std::string("S_") + axes[i] + axes[j];
            w.start("dcc", "result");
            w.attribute("id", name);
            w.attribute("refType", i == j ? "triaxcal_mainSensitivity" : "triaxcal_transverseSensitivity");
            text_element(w, "name", name + ": output along " + axes[i] + " per acceleration along " +
                                        axes[j] + (i == j ? " (main sensitivity)" : " (transverse sensitivity)"));
            w.start("dcc", "data");
            for (const point_group& g : groups) {
                w.start("dcc", "list");
                text_element(w, "name", std::string(g.with_uncertainty ? "with expanded uncertainty"
                                                                       : "without an uncertainty evaluation") +
                                            (!g.with_phase                 ? ", phase not determined"
                                             : g.with_uncertainty && !g.with_phase_uncertainty
                                                 ? ", phase without an uncertainty evaluation"
                                                 : ""));
                real_list_quantity(w, "basic_frequency", "Excitation frequency", g.frequency, "\\hertz", nullptr);
                real_list_quantity(w, "triaxcal_sensitivityMagnitude", name + " (signed modulus)",
                                   g.magnitude, unit, g.with_uncertainty ? &g.magnitude_uncertainty : nullptr);
                if (g.with_phase)
                    real_list_quantity(w, "triaxcal_sensitivityPhase", name + " phase", g.phase,
                                       "\\degree", g.with_phase_uncertainty ? &g.phase_uncertainty : nullptr);
                w.end();
            }
            w.end();
            w.end();
            ++written;
        }
    if (written == 0) throw error("dcc: the result determines no sensitivity; no certificate written");
    w.end();
    w.end();
    w.end();
}

}  // namespace

std::string dsi_sensitivity_unit(const std::string& results_unit) {
    if (results_unit == "m/s^2 per m/s^2") return "\\one";
    if (results_unit == "V per m/s^2") return "\\volt\\second\\tothe{2}\\metre\\tothe{-1}";
    if (results_unit == "mV per m/s^2") return "\\milli\\volt\\second\\tothe{2}\\metre\\tothe{-1}";
    throw error("dcc: cannot state the sensitivity unit \"" + results_unit +
                "\" in D-SI (known: \"m/s^2 per m/s^2\", \"V per m/s^2\", \"mV per m/s^2\"); "
                "no certificate written");
}

std::string write_certificate(const run_info& run, const calibration_result& result,
                              const lab::lab_info& lab, const certificate_options& options) {
    const std::string unit = dsi_sensitivity_unit(result.unit);
    xml_writer w;
    w.start("dcc", "digitalCalibrationCertificate", dcc_ns);
    w.attribute("xmlns:si", si_ns);
    w.attribute("schemaVersion", "3.1.2");
    administrative_data(w, run, result, lab, options);
    measurement_results(w, run, result, unit, options.traceability);
    w.end();
    return w.finish();
}

}  // namespace triaxcal::dcc
