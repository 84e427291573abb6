// A report writing one line (method, DUT, number of points) to <output_dir>/<file_name>.
#include <fstream>

#include "triaxcal/error.hpp"
#include "triaxcal/plugin.hpp"

namespace {

class line_report final : public triaxcal::report {
public:
    explicit line_report(const triaxcal::parameter_map& s) : file_name_(s.string("file_name")) {}
    void on_result(const triaxcal::run_info& run, const triaxcal::calibration_result& r) override {
        std::ofstream out(run.output_dir + "/" + file_name_);
        if (!out) throw triaxcal::error("cannot write " + run.output_dir + "/" + file_name_);
        out << r.method << ' ' << r.dut_id << ' ' << r.points.size() << '\n';
    }

private:
    std::string file_name_;
};

}  // namespace

TRIAXCAL_REPORT_PLUGIN("good-report", "1.0.0", line_report)
