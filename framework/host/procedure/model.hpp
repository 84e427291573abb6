#pragma once
/// The three input files, as loaded and checked: bench.yaml (triaxcal-bench/1), dut.yaml
/// (triaxcal-dut/1) and a YAML procedure (triaxcal-procedure/1). Formats: docs/*.md.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "budget/budget_file.hpp"
#include "triaxcal/dut.hpp"
#include "triaxcal/error.hpp"
#include "triaxcal/geometry.hpp"
#include "triaxcal/instrument.hpp"
#include "triaxcal/parameters.hpp"

namespace triaxcal::procedure {

/// The calibration certificate of a bench's reference instrument, as the bench file states it
/// (`roles.<role>.certificate`, docs/bench-format.md): what the traceability statement cites.
struct reference_certificate {
    std::string number;
    std::string issued_by;
    std::string date;          ///< yyyy-mm-dd, a valid date
    std::string traceable_to;  ///< "" when not given
    source_location where;
};

/// The roles whose instrument is a reference of the measurement and may name a lab-store asset
/// and state a certificate: reference, daq, environment.
bool is_reference_role(const std::string& role);

/// One role of bench.yaml bound to an instrument plugin.
struct role_binding {
    std::string role;
    std::string plugin;
    parameter_map settings;     ///< checked against the plugin's manifest, defaults filled
    source_location where;
    /// `asset`: the lab-store asset id of the instrument (reference roles only); "" none.
    std::string asset;
    source_location asset_where;
    std::optional<reference_certificate> certificate;  ///< `certificate`, reference roles only
};

struct bench_description {
    std::string file;
    std::string id;
    exciter_limits limits;      ///< roles.exciter.limits
    double ramp_s = 1.0;        ///< roles.exciter.ramp_s: ramp-up/down time per point
    std::map<std::string, role_binding> roles;  ///< exciter, reference, daq, dut, positioner
    std::optional<budget::budget_file> budget;  ///< `budget:`, the bench's uncertainty budget
    /// `lab:`, the laboratory file (triaxcal-lab/1) of runs on this bench: the `lab` setting of
    /// the reports that take one, unless the procedure gives it (docs/bench-format.md).
    std::string lab_file;
};

enum class amplitude_quantity { acceleration, velocity, displacement };

struct amplitude_spec {
    amplitude_quantity quantity = amplitude_quantity::acceleration;
    double value = 0;           ///< peak, SI (m/s², m/s or m)
};

/// At most this many frequencies per excitation, listed or swept: a low-frequency point lasts
/// seconds to minutes, so this is already days of bench time (docs/procedure-format.md).
inline constexpr int max_frequencies = 10000;

struct excitation_spec {
    std::vector<double> frequencies_hz;
    std::vector<source_location> frequency_where;  ///< one per frequency
    source_location frequencies_where;             ///< the frequencies_hz: or sweep: key
    source_location acquire_where;                 ///< the acquire_s: (or acquire_periods:) key
    amplitude_spec amplitude;
    source_location amplitude_where;
    double settle_periods = 0;  ///< settle time = max(settle_s, settle_periods / f)
    double settle_s = 0;
    double acquire_periods = 0; ///< acquisition time = max(acquire_s, acquire_periods / f)
    double acquire_s = 0;
    int repeats = 1;
    bool clip = false;          ///< on_limit: clip (true) or refuse (false)
};

struct report_spec {
    std::string format;         ///< a report plugin id
    parameter_map settings;
    source_location where;
};

/// `uncertainty:` of a procedure: how its results' uncertainties are checked.
struct uncertainty_spec {
    bool monte_carlo = false;   ///< validate each point's GUM result by Monte Carlo (as --monte-carlo)
};

/// How a verdict is decided against the limits (ILAC-G8:09/2019 §4.2, docs/procedure-format.md).
enum class decision_rule {
    simple,   ///< acceptance limits = tolerance limits; conditional where value ± U straddles one
    guarded,  ///< acceptance limits = tolerance limits moved inside by w = r·U (binary)
};

struct limits_spec {
    std::optional<double> main_tolerance_percent;  ///< |S_ii/nominal − 1| ≤ tol
    std::optional<double> transverse_max_percent;  ///< |S_ij/S_jj| ≤ max (where determined)
    std::optional<double> offset_max;              ///< |q_i| ≤ max, output unit (where determined)
    decision_rule rule = decision_rule::simple;
    double guard_factor = 0;                       ///< r of w = r·U (guarded; 1 unless given)
};

struct procedure {
    std::string file;
    std::string name;
    std::string method;
    parameter_map method_parameters;  ///< checked against the method's manifest
    std::vector<mounting> mountings;
    std::vector<source_location> mounting_where;
    std::vector<std::string> mounting_instructions;  ///< optional operator text per mounting
    excitation_spec excitation;
    std::vector<report_spec> reports;   ///< always contains "json"
    limits_spec limits;
    uncertainty_spec uncertainty;
    std::string bench_file;   ///< resolved relative to the procedure's directory; "" if not named
    std::string dut_file;
};

/// One excitation point after the bench-limit preflight, in run order within a mounting.
struct excitation_point {
    int mounting_index = 0;
    double frequency_hz = 0;
    double acceleration_mps2 = 0;  ///< peak table acceleration actually commanded
    double requested_mps2 = 0;     ///< before clipping
    double settle_s = 0;
    double acquire_s = 0;
    int repeats = 1;
    bool clipped = false;
    std::string note;              ///< why it was clipped
    source_location where;         ///< of the frequency in the procedure
};

}  // namespace triaxcal::procedure
