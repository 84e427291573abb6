/// From one record to the phasors a method works with: reference acceleration and DUT outputs.
#include <cmath>
#include <numbers>
#include <sstream>

#include "triaxcal/error.hpp"
#include "triaxcal/signal.hpp"

namespace triaxcal {

namespace {
constexpr double two_pi = 2 * std::numbers::pi;

dft_window window_of(amplitude_estimator est) {
    switch (est) {
        case amplitude_estimator::dft_hann: return dft_window::hann;
        case amplitude_estimator::dft_flattop: return dft_window::flattop;
        case amplitude_estimator::dft_rectangular: return dft_window::rectangular;
        case amplitude_estimator::sine_fit: break;
    }
    return dft_window::rectangular;
}

std::string record_context(const record& r) {
    std::ostringstream o;
    o << "record " << (r.file.empty() ? std::string("(in memory)") : r.file) << " (mounting "
      << r.mounting_index << ", " << r.frequency_hz << " Hz, repeat " << r.repeat << ")";
    return o.str();
}

/// Fits of the three DUT channels on one time base at one frequency, with the chosen estimator.
std::array<sine_fit, 3> fit_dut(std::span<const double> t, const record& r, double frequency_hz,
                                amplitude_estimator est) {
    std::array<sine_fit, 3> out;
    if (est == amplitude_estimator::sine_fit) {
        const std::array<std::span<const double>, 3> ch = {r.dut[0], r.dut[1], r.dut[2]};
        const std::vector<sine_fit> fits = fit_sine_3(t, ch, frequency_hz);
        for (int i = 0; i < 3; ++i) out[i] = fits[i];
    } else {
        for (int i = 0; i < 3; ++i) out[i] = windowed_dft(t, r.dut[i], frequency_hz, window_of(est));
    }
    return out;
}

/// The DUT's excitation frequency on its own clock: a 4-parameter fit of its strongest axis,
/// started at the nominal frequency.
double dut_clock_frequency(std::span<const double> t, const record& r) {
    const std::array<std::span<const double>, 3> ch = {r.dut[0], r.dut[1], r.dut[2]};
    const std::vector<sine_fit> nominal = fit_sine_3(t, ch, r.frequency_hz);
    std::size_t strongest = 0;
    for (std::size_t i = 1; i < 3; ++i)
        if (std::abs(nominal[i].amplitude) > std::abs(nominal[strongest].amplitude)) strongest = i;
    return fit_sine_4(t, r.dut[strongest], r.frequency_hz).frequency_hz;
}

void check_record(const record& r) {
    if (r.ref.size() != r.t.size())
        throw analysis_error("the reference has " + std::to_string(r.ref.size()) +
                             " samples but its time base has " + std::to_string(r.t.size()));
    const std::vector<double>& tb = r.synchronized ? r.t : r.dut_t;
    if (!r.synchronized && r.dut_t.empty())
        throw analysis_error("the record is unsynchronized but has no DUT time base");
    static constexpr const char* axis[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
        if (r.dut[i].size() != tb.size())
            throw analysis_error(std::string("DUT channel ") + axis[i] + " has " +
                                 std::to_string(r.dut[i].size()) + " samples but " +
                                 (r.synchronized ? "the time base" : "the DUT time base") +
                                 " has " + std::to_string(tb.size()));
}
}  // namespace

record_amplitudes estimate_amplitudes(const record& r, const record_set_header& h,
                                      amplitude_estimator est) {
    try {
        check_record(r);
        const double f = r.frequency_hz;
        const sine_fit ref = est == amplitude_estimator::sine_fit
                                 ? fit_sine_3(r.t, r.ref, f)
                                 : windowed_dft(r.t, r.ref, f, window_of(est));
        record_amplitudes out;
        out.frequency_hz = f;
        // Eq. (11): a = jω·v for a sinusoid; the j keeps the phase the paper's modulus drops.
        out.reference_accel = h.reference == reference_quantity::velocity
                                  ? complex(0, two_pi * f) * ref.amplitude
                                  : ref.amplitude;
        out.reference_residual_rms = ref.residual_rms;
        out.reference_samples = ref.samples;
        out.synchronized = r.synchronized;

        const std::span<const double> tb = r.synchronized ? r.t : r.dut_t;
        out.dut_frequency_hz = r.synchronized ? f : dut_clock_frequency(tb, r);
        const std::array<sine_fit, 3> dut = fit_dut(tb, r, out.dut_frequency_hz, est);
        for (int i = 0; i < 3; ++i) {
            out.dut[i] = dut[i].amplitude;
            out.dut_dc[i] = dut[i].offset;
            out.dut_residual_rms[i] = dut[i].residual_rms;
        }
        out.dut_samples = tb.size();
        return out;
    } catch (const analysis_error& e) {
        throw analysis_error(record_context(r) + ": " + e.what());
    }
}

vec3 align_unsynchronized(const std::array<complex, 3>& v, const vec3& expected) {
    for (const complex& z : v)
        if (!std::isfinite(z.real()) || !std::isfinite(z.imag()))
            throw analysis_error("align_unsynchronized: the DUT phasors must be finite");
    const double expected_norm = std::sqrt(expected[0] * expected[0] +
                                           expected[1] * expected[1] + expected[2] * expected[2]);
    if (!(expected_norm > 0 && std::isfinite(expected_norm)))
        throw analysis_error(
            "align_unsynchronized: the expected response must be finite and non-zero to fix the "
            "sign");
    // Σ Im(V_i·e^{−jψ})² is least where 2ψ = arg(Σ V_i²); ψ is defined modulo π, the sign
    // ambiguity that `expected` resolves.
    const complex square_sum = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    const double psi = 0.5 * std::arg(square_sum);
    const complex rot = std::polar(1.0, -psi);
    vec3 out{};
    double agreement = 0;
    for (int i = 0; i < 3; ++i) {
        out[i] = (v[i] * rot).real();
        agreement += out[i] * expected[i];
    }
    if (agreement < 0)
        for (double& x : out) x = -x;
    return out;
}

}  // namespace triaxcal
