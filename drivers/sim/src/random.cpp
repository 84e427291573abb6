#include "triaxcal/sim/random.hpp"

#include <cmath>

namespace triaxcal::sim {

std::uint64_t splitmix64(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

std::uint64_t stream_seed(std::uint64_t run_seed, std::string_view role) {
    // FNV-1a of the role name, mixed with the run seed through two splitmix64 steps so that
    // neighbouring seeds and similar role names still give unrelated streams.
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const char c : role) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001b3ULL;
    }
    std::uint64_t state = run_seed;
    std::uint64_t mixed = splitmix64(state) ^ h;
    return splitmix64(mixed);
}

double random_stream::uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double random_stream::gaussian() {
    if (has_spare_) {
        has_spare_ = false;
        return spare_;
    }
    double u = 0, v = 0, s = 0;
    do {
        u = 2.0 * uniform() - 1.0;
        v = 2.0 * uniform() - 1.0;
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double k = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * k;
    has_spare_ = true;
    return u * k;
}

}  // namespace triaxcal::sim
