// The dcc report: the calibration result as a PTB Digital Calibration Certificate (DCC 3.1.2),
// certificate.dcc.xml in the run's output directory. Written only after it validated against
// the schema, aside and renamed (triaxcal/output_file.hpp) so that no reader ever sees a
// certificate that is half written or does not validate.
#include <filesystem>

#include "dcc_certificate.hpp"
#include "lab_info.hpp"
#include "triaxcal/error.hpp"
#include "triaxcal/output_file.hpp"
#include "triaxcal/plugin.hpp"

namespace {

namespace fs = std::filesystem;

class dcc_report final : public triaxcal::report {
public:
    explicit dcc_report(const triaxcal::parameter_map& settings)
        : lab_(settings.string_or("lab", "")),
          schema_dir_(settings.string_or("schema_dir", "")) {
        options_.certificate_number = settings.string_or("certificate_number", "");
        options_.customer = settings.string_or("customer", "");
        options_.performance_location = settings.string_or("performance_location", "laboratory");
        options_.dut_manufacturer = settings.string_or("dut_manufacturer", "");
        options_.dut_model = settings.string_or("dut_model", "");
        options_.dut_serial = settings.string_or("dut_serial", "");
        if (schema_dir_.empty()) schema_dir_ = TRIAXCAL_DCC_SCHEMA_DIR;
        traceability_ = settings.string_or("traceability", "");
    }

    void on_result(const triaxcal::run_info& run, const triaxcal::calibration_result& r) override {
        const fs::path dir(run.output_dir);
        const fs::path file = dir / "certificate.dcc.xml";
        const triaxcal::lab::lab_info lab =
            triaxcal::lab::load_report_lab(lab_, run.procedure, file, "dcc");
        std::string xml;
        try {
            triaxcal::dcc::certificate_options o = options_;
            o.traceability = triaxcal::report_support::load_traceability(traceability_, lab, run.bench_id);
            xml = triaxcal::dcc::write_certificate(run, r, lab, o);
            triaxcal::dcc::validate_certificate(xml, schema_dir_);
        } catch (const triaxcal::error& e) {
            throw triaxcal::error(file.string() + ": cannot write: " + e.what());
        }
        std::error_code ec;
        fs::create_directories(dir, ec);
        triaxcal::write_file_atomically(file, xml);
    }

private:
    std::string lab_;
    fs::path schema_dir_;
    std::string traceability_;  ///< the run's inputs/traceability.json (set by the host); "" none
    triaxcal::dcc::certificate_options options_;
};

}  // namespace

TRIAXCAL_REPORT_PLUGIN("dcc", "1.0.0", dcc_report)
