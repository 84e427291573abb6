#pragma once
/// The method the loader-test plugins share: it reports what it was given (the first record's
/// frequency, the record count and the "gain" parameter), so a test can tell that a call really
/// reached code inside the library.
#include "triaxcal/method.hpp"

namespace loader_test {

class echo_method final : public triaxcal::method {
public:
    std::vector<triaxcal::calibration_point> analyze(const triaxcal::record_set& records,
                                                     const triaxcal::parameter_map& params) override {
        triaxcal::calibration_point p;
        p.frequency_hz = records.records.empty() ? 0.0 : records.records.front().frequency_hz;
        p.records = static_cast<int>(records.records.size());
        p.sensitivity[0][0] = params.number_or("gain", 1.0);
        p.condition_number = 1;
        return {p};
    }
};

}  // namespace loader_test
