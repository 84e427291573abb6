#pragma once
/// Helpers shared by method plugins: grouping a record set by excitation frequency, referring
/// DUT phasors to the reference acceleration, the noise of a fitted phasor, and the signed
/// modulus and phase a calibration_point reports. Kept small and free of heavy includes.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "triaxcal/geometry.hpp"
#include "triaxcal/parameters.hpp"
#include "triaxcal/record.hpp"
#include "triaxcal/signal.hpp"

namespace triaxcal {

/// The records taken at one nominal excitation frequency (all mountings, all repeats).
struct frequency_group {
    double frequency_hz = 0;               ///< the nominal frequency, as the procedure stated it
    std::vector<std::size_t> records;      ///< indices into record_set::records, in set order
};

/// Group records by nominal frequency (equal within a relative 1e-9, so values read back from
/// text still group), in increasing frequency. Throws analysis_error on an empty record set or
/// a non-positive frequency.
TRIAXCAL_API std::vector<frequency_group> group_by_frequency(const record_set& records);

/// The records at one frequency as an estimator consumes them: each record's amplitudes and
/// its nominal mounting, in set order.
struct frequency_amplitudes {
    double frequency_hz = 0;
    std::vector<record_amplitudes> amplitudes;
    std::vector<mounting> mountings;
};

/// group_by_frequency, then estimate_amplitudes of every record with `estimator`: what every
/// method does before its own estimator runs.
TRIAXCAL_API std::vector<frequency_amplitudes> amplitudes_by_frequency(const record_set& records,
                                                                      amplitude_estimator estimator);

/// Per output axis, whether every record reports a non-zero fit residual, so 1/σ² weights can
/// be used; false means unit weights (noise-free data: 1/0 would make one record all there is).
TRIAXCAL_API std::array<bool, 3> noise_weighted_axes(std::span<const record_amplitudes> amplitudes);

/// "<method> at <f> Hz: ", the start of every analysis_error a method raises about one frequency.
TRIAXCAL_API std::string analysis_context(const std::string& method, double frequency_hz);
/// What every estimator core checks first: one nominal mounting per record, and at least one
/// record. Throws analysis_error ("<method> at <f> Hz: 4 records but 3 mountings").
TRIAXCAL_API void require_mounting_per_record(const std::string& method, double frequency_hz,
                                              std::size_t records, std::size_t mountings);

/// The method parameter `estimator` ("sine-fit", "dft-hann", "dft-flattop", "dft-rectangular")
/// as an amplitude_estimator; "sine-fit" when the parameter is absent. Throws triaxcal::error
/// naming the parameter on any other value.
TRIAXCAL_API amplitude_estimator estimator_parameter(const parameter_map& params);

/// The DUT output phasors referred to the reference acceleration: V·|A|/A, so that
/// referred / |A| is the transfer W = V/A. For a DUT on its own clock (no common time base) the
/// phase against the reference is unknown: the phasors are aligned onto the real axis with
/// align_unsynchronized, signed to agree with the nominal response nominal_sensitivity·motion,
/// and returned with zero imaginary parts. A record without reference motion (|A| = 0) gives
/// zeros: it carries no information about the sensitivity.
TRIAXCAL_API std::array<complex, 3> referred_phasors(const record_amplitudes& a,
                                                     const mounting& nominal,
                                                     double nominal_sensitivity);

/// The transfer W = V/A of one record (referred_phasors divided by |A|); real for a DUT on its
/// own clock. Throws analysis_error when the record has no reference motion.
TRIAXCAL_API std::array<complex, 3> transfer_phasors(const record_amplitudes& a,
                                                     const mounting& nominal,
                                                     double nominal_sensitivity);

/// Standard deviation of the real (and of the imaginary) part of a phasor fitted to `samples`
/// samples with white residual `residual_rms`: rms·√(2/N). 0 when either is 0.
TRIAXCAL_API double phasor_sigma(double residual_rms, std::size_t samples);
/// Standard deviation of a fitted mean level: rms·√(1/N). 0 when either is 0.
TRIAXCAL_API double mean_sigma(double residual_rms, std::size_t samples);

/// What the host tells a method's estimator while it differentiates it one record at a time
/// (the budget's record-noise propagation, through method::estimate): inside one
/// record_perturbation_scope on a thread, the first call passes the base records, and every
/// later call the same records and mountings with only record `changed` altered (its phasors
/// and mean levels; its mounting, noise figures and clock as in the base). An estimator may
/// update what it summed over the base instead of summing every record again, which makes the
/// host's derivatives linear in the records instead of quadratic; it may as well ignore this.
struct record_perturbation {
    std::uint64_t scope = 0;  ///< 0: no perturbation in progress; else the scope's id
    bool base = true;         ///< this call passes the base records
    std::size_t changed = 0;  ///< when !base, the record that differs from the base
};

/// The perturbation the estimate call being made on this thread belongs to.
TRIAXCAL_API record_perturbation current_record_perturbation();

/// Host side: opens a scope on this thread (the next estimate call passes the base records),
/// and closes it, restoring the enclosing state, when destroyed.
class TRIAXCAL_API record_perturbation_scope {
public:
    record_perturbation_scope();
    ~record_perturbation_scope();
    record_perturbation_scope(const record_perturbation_scope&) = delete;
    record_perturbation_scope& operator=(const record_perturbation_scope&) = delete;
    /// Calls from now on pass the base records with record `k` changed.
    void perturb(std::size_t k);

private:
    record_perturbation enclosing_;
};

/// The one dispatch of an estimator that keeps a one-record updater (axis-by-axis,
/// tilted-clamp, matrix-lsq): inside the host's record_perturbation_scope, the base call sets
/// the updater's base (`set_base()`, which also estimates into the output) and each later call
/// is served by `updater.update(changed, amplitudes[changed], out)`. Returns false — estimate
/// in full — outside any scope, while the results are being made, for a base from another
/// scope (`updater_scope`, the scope the base was set in; keep it beside the updater, both
/// thread_local), for a different number of records, or when the updater refuses.
/// Updater: `std::size_t records() const` and `bool update(std::size_t, const
/// record_amplitudes&, Estimate&)`.
template <class Updater, class SetBase, class Estimate>
bool estimate_through_updater(Updater& updater, std::uint64_t& updater_scope,
                              std::span<const record_amplitudes> amplitudes, SetBase&& set_base,
                              Estimate& out);

/// Whether the estimate call being made on this thread is the one results are reported from (the
/// default method::analyze()): then point_estimate's fit statistics and covariance are read and
/// must be filled. Every other call — the host's derivatives and Monte Carlo trials — reads the
/// parameters alone, and an estimator may skip computing the rest.
TRIAXCAL_API bool estimating_for_results();

/// Opened by the default analyze() around its estimate calls (restores the enclosing state).
class TRIAXCAL_API results_estimate_scope {
public:
    results_estimate_scope();
    ~results_estimate_scope();
    results_estimate_scope(const results_estimate_scope&) = delete;
    results_estimate_scope& operator=(const results_estimate_scope&) = delete;

private:
    bool enclosing_;
};

/// A complex sensitivity as calibration_point reports it: modulus signed by the sign of the real
/// part, and the phase left once that sign is moved out, in (−90°, 90°].
struct signed_polar {
    double modulus = 0;     ///< |s|·sign(Re s) (sign + when Re s = 0 and the phase is +90°)
    double phase_deg = 0;   ///< arg(s·sign), degrees, in (−90, 90]
};
TRIAXCAL_API signed_polar to_signed_polar(complex s);

template <class Updater, class SetBase, class Estimate>
bool estimate_through_updater(Updater& updater, std::uint64_t& updater_scope,
                              std::span<const record_amplitudes> amplitudes, SetBase&& set_base,
                              Estimate& out) {
    const record_perturbation hint = current_record_perturbation();
    if (hint.scope == 0 || estimating_for_results()) return false;
    if (hint.base) {
        updater_scope = 0;  // a throwing set_base leaves no base to update
        set_base();
        updater_scope = hint.scope;
        return true;
    }
    return hint.scope == updater_scope && amplitudes.size() == updater.records() &&
           hint.changed < amplitudes.size() &&
           updater.update(hint.changed, amplitudes[hint.changed], out);
}

}  // namespace triaxcal
