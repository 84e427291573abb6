#pragma once
/// A calibration method: an estimator from records to a sensitivity matrix per frequency.
/// It sees only records (never instruments) and is built as a plugin of kind "method".
#include <memory>
#include <vector>

#include "triaxcal/parameters.hpp"
#include "triaxcal/record.hpp"
#include "triaxcal/result.hpp"

namespace triaxcal {

class TRIAXCAL_API method {
public:
    virtual ~method() = default;
    /// Analyse a record set. `params` has been checked against the manifest and has every
    /// default filled in. Throws analysis_error with a reason the data cannot support.
    virtual std::vector<calibration_point> analyze(const record_set& records,
                                                   const parameter_map& params) = 0;
};

using method_factory = std::unique_ptr<method> (*)();

}  // namespace triaxcal
