#pragma once
/// The figures of a calibration report, built from results: what the html report inlines as
/// SVG and the pdf certificate draws on its pages.
#include <optional>
#include <string>
#include <vector>

#include "plot.hpp"
#include "triaxcal/result.hpp"

namespace triaxcal::report_support {

/// A result with the name its series get in a legend ("matrix-lsq, 2026-12-13T14:05:09Z").
struct labelled_result {
    std::string label;
    const calibration_result* result = nullptr;
};

/// The main sensitivity S_ii of each axis against frequency (log axis), one chart per axis and
/// one series per result, with error bars of the expanded uncertainty (the paper's Figs. 3–8).
/// Axes no result determines are left out. Empty when none is determined.
std::optional<plot::figure> main_sensitivity_figure(const std::vector<labelled_result>& runs);

/// A result with the time of its run, in years (a decimal year: 2026.97).
struct dated_result {
    double year = 0;
    const calibration_result* result = nullptr;
};

/// The decimal year of an ISO 8601 UTC time ("2026-12-13T14:05:09Z"), or nothing when `utc` is
/// not one.
std::optional<double> decimal_year(const std::string& utc);

/// An asset's history: each main sensitivity S_ii against the date of its calibration, one chart
/// per axis and one series per frequency, with error bars of the expanded uncertainty U. Empty
/// when fewer than two of the results are of different days (a comparison, not a history).
std::optional<plot::figure> history_figure(std::vector<dated_result> runs);

/// |S_ii| and the phase of S_ii against frequency, the three axes as series (a Bode plot); the
/// phase with error bars where its uncertainty is evaluated. Empty when nothing is determined.
std::optional<plot::figure> frequency_response_figure(const calibration_result& r);

/// The transverse sensitivity ratios S_ij/S_jj (i ≠ j) in % against frequency, with error bars
/// U(S_ij)/|S_jj|. Empty when the method determines no transverse entry.
std::optional<plot::figure> transverse_figure(const calibration_result& r);

/// One channel of one record: its samples with the three-parameter sine fitted at the nominal
/// frequency, and the residuals below.
struct record_trace {
    std::string title;  ///< "records/0001-m1-f0.2-r1.csv, DUT z"
    std::string unit;   ///< of the samples
    double frequency_hz = 0;
    std::vector<double> t, y;
};
plot::figure record_figure(const record_trace& trace);

/// "x", "y", "z".
inline char axis_name(int i) { return "xyz"[i]; }

}  // namespace triaxcal::report_support
