#pragma once
// The sample run and result the report and results-codec tests share (header-only, like
// plugins/methods/testing): one result that uses every field a report can be given — a point with
// everything (offset, covariance, static fit, notes, a budget, transverse and Monte Carlo
// uncertainty, the phase's uncertainty and its Monte Carlo check, environment), a point with the main and one transverse uncertainty, and a sparse
// point (main sensitivities only, no uncertainty) — with values that need all 17 significant
// digits, and the decision and conformity checks of limits under simple acceptance. A test that
// needs something else (an extreme value, another DUT id) changes its copy.
//
// And the certificate sample the html, pdf and report benchmarks render (certificate_run,
// certificate_result, certificate_record_set): up to 20 frequencies, every part a certificate
// shows filled, with numbers whose GUM 7.2.6 rounding is known.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "triaxcal/report.hpp"
#include "triaxcal/result.hpp"

namespace triaxcal::report_testing {

/// A run that starts before and ends after midnight UTC (the DCC's begin and end dates differ),
/// with the largest seed (it must survive as an integer).
inline run_info sample_run(const std::string& output_dir = "") {
    run_info run;
    run.procedure = "procedures/method3-matrix.yaml";
    run.output_dir = output_dir;
    run.bench_id = "sim-lf-bench";
    run.dut_id = "MEMS-SIM-0001";
    run.method = "matrix-lsq";
    run.seed = std::numeric_limits<unsigned long long>::max();
    run.started_utc = "2026-12-13T23:05:09Z";
    run.finished_utc = "2026-12-14T00:40:00Z";
    run.triaxcal_version = "0.1.0";
    return run;
}

/// The frequencies of sample_result(): 0.5 Hz (everything), 2 Hz (main and S_xy uncertainty),
/// 6 Hz (sparse).
inline constexpr double sample_frequencies[3] = {0.5, 2, 6};

inline calibration_result sample_result() {
    calibration_result r;
    r.method = "matrix-lsq";
    r.dut_id = "MEMS-SIM-0001";
    r.unit = "m/s^2 per m/s^2";
    r.notes = {"note: 0.5 Hz: clipped to 0.237 m/s^2 <stroke & limits>", "ünïcode note"};
    for (int n = 0; n < 3; ++n) {
        calibration_point p;
        p.frequency_hz = sample_frequencies[n];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                if (n == 2 && i != j) continue;  // sparse: a tilted-clamp-like point
                p.sensitivity[i][j] =
                    (i == j ? 1.0121000000000002 - 0.01 * i : 0.010900000000000002 * (j - i)) -
                    n * 1.0 / 3.0e4;
                if (n < 2) p.phase_deg[i][j] = -4.1000000000000001 * (n + 1) + i - j / 7.0;
            }
        p.sensitivity[1][1] = -0.98709999999999998;  // a signed modulus
        p.phase_deg[2][0].reset();                   // an entry whose phase is not determined
        p.residual_rms = 0.020000000000000004;
        p.condition_number = n == 2 ? 1 : 1.0000000000000002;
        p.records = 4;
        p.dof = n == 2 ? 0 : 4;
        if (n < 2) {
            point_uncertainty u;
            u.coverage_probability = 0.9545;
            u.main[0] = axis_uncertainty{0.00093, 62.6, 2.0400000000000000355, 0.0018972};
            u.main[1] = axis_uncertainty{0.0011, 0, 2, 0.0022};  // infinite dof: "inf"
            u.main[2] = axis_uncertainty{0.0012345678901234567, 12.5, 2.2281388519649385, 0.0027507};
            u.transverse[0][1] = entry_uncertainty{0.00074, 23.7, 2.11, 0.0015614};
            p.uncertainty = u;
        }
        r.points.push_back(p);
    }
    calibration_point& full = r.points[0];
    full.offset = vec3{0.1, -1.0 / 3.0, 0.25};
    full.parameters = {"S_xx", "q_x"};
    full.covariance = {1e-10, -3.3333333333333335e-12, -3.3333333333333335e-12, 4.9e-324};
    static_response st;
    st.sensitivity[0][0] = 1.0 / 3;
    st.offset = vec3{0.1, 0.2, 0.3};
    st.residual_rms = 1.5e-4;
    st.dof = 5;
    st.parameters = {"S0_xx"};
    st.covariance = {2.5e-9};
    st.en = {0.25, std::nullopt, -1.75};
    full.static_fit = st;
    full.notes = {"static check: S_xx(0.5 Hz) differs from S0_xx"};
    point_uncertainty& u = *full.uncertainty;
    budget_row row{"record noise", "type-a", "normal", 1, 996, "fit residuals", {}};
    row.axes[0] = budget_entry{1, 1e-4};
    row.axes[2] = budget_entry{-0.5, 2e-4};
    u.budget = {row};
    u.covariance = {1e-10, 2e-12, 2e-12, 4e-12};
    u.monte_carlo_trials = 1234567;
    u.monte_carlo[0] = monte_carlo_check{0.00092, 1.0081, 1.0157, 5e-6, 1e-6, 2e-6, true, false};
    // Not validated, but within the adaptive Monte Carlo's own precision (|d| < 2δ).
    u.monte_carlo[2] = monte_carlo_check{0.001, 0.997, 1.003, 5e-6, 7e-6, 2e-6, false, true};
    // The phase: a row's part in degrees, two axes' uncertainty, one Monte Carlo check (/4).
    u.budget[0].phase_standard_deg[0] = 0.0021;
    u.phase[0] = phase_uncertainty{0.0035, 0, 2.0, 0.007};  // infinite dof: "inf"
    u.phase[2] = phase_uncertainty{1.0 / 3, 41.5, 2.07, 0.69};
    u.monte_carlo_phase[0] = monte_carlo_check{0.0036, -4.107, -4.093, 5e-5, 1e-5, 8e-5, false, true};
    u.notes = {"an uncertainty note"};
    full.temperature_c = observed_range{23.1, 22.9, 23.4};

    // Limits under simple acceptance, as sequencer::apply_limits decides them (p_c from mpmath):
    // S_xx at 0.5 Hz against 1 ± 2 % (its interval inside: pass), the transverse ratio
    // |S_yx/S_xx| at 0.5 Hz against at most 1.08 % with U not known (decided on the value alone,
    // p_c unknown), and S_zz at 2 Hz against 1 ± 1 %, its interval reaching below the lower limit
    // (0.98934 < 0.99): a conditional pass.
    decision_statement d;
    d.rule = "simple-acceptance";
    d.guard_factor = 0;
    d.statement =
        "Decision rule: simple acceptance (ILAC-G8:09/2019 §4.2.1, w = 0). Statement: conditional "
        "pass.";
    r.decision = d;
    conformity_check main;
    main.frequency_hz = 0.5;
    main.quantity = "S_xx";
    main.value = *full.sensitivity[0][0];
    main.expanded = 0.0018972 * main.value;
    main.coverage_factor = 2.0400000000000000355;
    main.unit = r.unit;
    main.lower = 0.98;
    main.upper = 1.02;
    main.accept_lower = 0.98;
    main.accept_upper = 1.02;
    main.probability_of_conformity = 1.0;  // 1 − 2.4e-17
    main.outcome = verdict::pass;
    conformity_check ratio;
    ratio.frequency_hz = 0.5;
    ratio.quantity = "S_yx/S_xx";
    ratio.value = 0.0107696867898429;  // 0.010900000000000002 / S_xx
    ratio.expanded = std::nan("");
    ratio.unit = "1";
    ratio.upper = 0.0108;
    ratio.accept_upper = 0.0108;
    ratio.probability_of_conformity = std::nan("");
    ratio.outcome = verdict::pass;
    conformity_check straddling;
    straddling.frequency_hz = 2;
    straddling.quantity = "S_zz";
    straddling.value = *r.points[1].sensitivity[2][2];
    straddling.expanded = 0.0027507 * straddling.value;
    straddling.coverage_factor = 2.2281388519649385;
    straddling.unit = r.unit;
    straddling.lower = 0.99;
    straddling.upper = 1.01;
    straddling.accept_lower = 0.99;
    straddling.accept_upper = 1.01;
    straddling.probability_of_conformity = 0.95424070868012635;
    straddling.outcome = verdict::conditional_pass;
    r.conformity = {main, ratio, straddling};
    r.outcome = verdict::conditional_pass;
    return r;
}

// ---- the certificate sample ----
/// The run of certificate_result(): sample_run() with a DUT id that needs escaping in HTML and
/// XML, a small seed, and the shipped procedure (the pdf reads it).
inline run_info certificate_run(const std::filesystem::path& out) {
    run_info r = sample_run(out.string());
    r.procedure = std::string(TRIAXCAL_SOURCE_DIR) + "/procedures/method3-matrix.yaml";
    r.dut_id = "MEMS <SIM> & 0001";
    r.seed = 7;
    r.started_utc = "2026-12-13T14:05:09Z";
    r.finished_utc = "2026-12-13T16:40:00Z";
    return r;
}

/// `frequencies` points (at most 20); S_xx at point n is 1.012036 + n·1e-4 with U = 0.0019 (k
/// = 2.04), so its rounded text is known: "1.0120", "1.0121", … ± "0.0019".
inline calibration_result certificate_result(int frequencies = 4, bool with_decision = true) {
    calibration_result r;
    r.method = "matrix-lsq";
    r.dut_id = "MEMS <SIM> & 0001";
    r.unit = "m/s^2 per m/s^2";
    r.outcome = verdict::pass;
    r.notes = {"note: 0.2 Hz: excitation clipped to 0.237 m/s^2 <stroke & velocity limits>"};
    for (int n = 0; n < frequencies; ++n) {
        calibration_point p;
        // The one-third-octave series 0.2 … 16 Hz, spread over `frequencies` points (ends
        // included).
        static const double third_octaves[20] = {0.2, 0.25, 0.315, 0.4, 0.5,  0.63, 0.8,
                                                 1,   1.25, 1.6,   2,   2.5,  3.15, 4,
                                                 5,   6.3,  8,     10,  12.5, 16};
        p.frequency_hz =
            third_octaves[frequencies > 1 ? (19 * n + (frequencies - 1) / 2) / (frequencies - 1)
                                          : 0];
        point_uncertainty u;
        u.coverage_probability = 0.9545;
        for (int i = 0; i < 3; ++i) {
            const double s = (i == 1 ? -1 : 1) * (1.012036 + n * 1e-4 - 0.01 * i);
            p.sensitivity[i][i] = s;
            p.phase_deg[i][i] = -0.35 * (n + 1) - 0.1 * i;
            u.main[i] =
                axis_uncertainty{0.0019 / 2.04 / std::fabs(s), 62.6, 2.04, 0.0019 / std::fabs(s)};
            u.phase[i] = phase_uncertainty{0.06, 40, 2.05, 0.123};
            for (int j = 0; j < 3; ++j)
                if (i != j) {
                    p.sensitivity[i][j] = 0.0123 * (j - i) + 1e-4 * n;
                    p.phase_deg[i][j] = 3.0 * (j - i);
                    u.transverse[i][j] = entry_uncertainty{0.00074, 23.7, 2.11, 0.0015614};
                }
        }
        budget_row ref{"reference vibrometer",
                       "type-b",
                       "normal",
                       2,
                       0,
                       "calibration certificate PTB-1.71-2026-0815",
                       {}};
        budget_row angle{"mounting angles",        "type-b", "rectangular", std::sqrt(3.0), 0,
                         "±0.05° about each axis", {}};
        budget_row noise{"repeatability", "type-a", "normal", 1, 11, "", {}};
        for (int i = 0; i < 3; ++i) {
            ref.axes[i] = budget_entry{1, 0.0005};
            angle.axes[i] = budget_entry{0.87, 0.00021};
            noise.axes[i] = budget_entry{1, 0.00031 + 1e-5 * i};
        }
        u.budget = {ref, angle, noise};
        p.uncertainty = u;
        p.records = 8;
        p.temperature_c = observed_range{23.04, 22.98, 23.11};
        p.humidity_percent = observed_range{45.1, 44.8, 45.6};
        r.points.push_back(p);
    }
    if (with_decision) {
        r.decision = decision_statement{
            "guarded-acceptance", 1,
            "Conforms: every checked sensitivity lies inside its acceptance limits "
            "(guarded acceptance, w = 1·U)"};
        conformity_check c;
        c.frequency_hz = r.points[0].frequency_hz;
        c.quantity = "S_xx";
        c.value = *r.points[0].sensitivity[0][0];
        c.expanded = 0.0019;
        c.coverage_factor = 2.04;
        c.unit = r.unit;
        c.lower = 0.95;
        c.upper = 1.05;
        c.accept_lower = 0.9519;
        c.accept_upper = 1.0481;
        c.probability_of_conformity = 0.99999;
        c.outcome = verdict::pass;
        r.conformity.push_back(c);
        c.quantity = "S_xy/S_yy";
        c.value = 0.0122;
        c.expanded = 0.0016;
        c.unit = "1";
        c.lower.reset();
        c.accept_lower.reset();
        c.upper = 0.02;
        c.accept_upper = 0.0184;
        r.conformity.push_back(c);
    }
    return r;
}

/// A record set of one record per frequency in `dir` (recordset.yaml and records/*.csv): the DUT
/// z channel a sine at the frequency plus a small offset, x and y a tenth of it.
inline void certificate_record_set(const std::filesystem::path& dir, const calibration_result& r) {
    std::filesystem::create_directories(dir / "records");
    std::ofstream index(dir / "recordset.yaml");
    index << "format: triaxcal-recordset/3\ndut: {id: D, output: {kind: digital, unit: "
             "m/s^2}}\nrecords:\n";
    int n = 0;
    for (const auto& p : r.points) {
        const std::string name = "records/" + std::to_string(++n) + "-f" +
                                 std::to_string(p.frequency_hz).substr(0, 5) + ".csv";
        std::ofstream csv(dir / name);
        csv << "t_s,ref,x,y,z\n";
        const int samples = 800;
        const double duration = 3.0 / p.frequency_hz;
        for (int k = 0; k < samples; ++k) {
            const double t = duration * k / samples;
            const double z = 0.4 * std::sin(2 * M_PI * p.frequency_hz * t) + 0.01 +
                             0.002 * std::sin(2 * M_PI * 7.3 * k / samples * 50);
            csv << t << ',' << 0.1 << ',' << 0.1 * z << ',' << 0.05 * z << ',' << z << '\n';
        }
        csv.close();
        index << "  - {file: " << name << ", bytes: " << std::filesystem::file_size(dir / name)
              << ", frequency_hz: " << p.frequency_hz
              << ", mounting: {fixture: clamp, theta_deg: 35, alpha_deg: 45}}\n";
    }
}

}  // namespace triaxcal::report_testing
