#pragma once
/// Random streams of the simulated bench. Every stream is derived from the run seed and a role
/// name, so one seed gives bit-identical samples and different roles draw independent streams.
/// The draws are computed here rather than by std:: distributions, whose output differs between
/// standard libraries: a record set simulated on one platform can be reproduced on another.
#include <cstdint>
#include <random>
#include <string_view>

#include "triaxcal/abi.hpp"

namespace triaxcal::sim {

/// One step of splitmix64 (Steele, Lea, Flood 2014): advances `state`, returns a mixed value.
TRIAXCAL_API std::uint64_t splitmix64(std::uint64_t& state);

/// Seed of the stream that `role` ("exciter", "dut", …) draws in a run seeded with `run_seed`.
TRIAXCAL_API std::uint64_t stream_seed(std::uint64_t run_seed, std::string_view role);

/// A Mersenne Twister stream with portable uniform and Gaussian draws.
class TRIAXCAL_API random_stream {
public:
    explicit random_stream(std::uint64_t seed = 0) : engine_(seed) {}
    /// The stream of `role` in a run seeded with `run_seed`.
    random_stream(std::uint64_t run_seed, std::string_view role)
        : engine_(stream_seed(run_seed, role)) {}
    /// Uniform in [0, 1) with 53 random bits.
    double uniform();
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Standard normal (Marsaglia's polar method; the second value of each pair is kept).
    double gaussian();

private:
    std::mt19937_64 engine_;
    double spare_ = 0;
    bool has_spare_ = false;
};

}  // namespace triaxcal::sim
