// The pdf report: certificate.pdf in the run's output directory, a calibration certificate drawn
// with Cairo and Pango. Only a completed run gets one: for an aborted or failed run nothing is
// written and the report says why (on_run_end), so no half certificate can ever be signed.
#include <filesystem>

#include "lab_info.hpp"
#include "pdf_certificate.hpp"
#include "triaxcal/error.hpp"
#include "triaxcal/plugin.hpp"

namespace {

namespace fs = std::filesystem;

class pdf_report final : public triaxcal::report {
public:
    explicit pdf_report(const triaxcal::parameter_map& settings) : lab_(settings.string_or("lab", "")) {
        options_.certificate_number = settings.string_or("certificate_number", "");
        options_.customer = settings.string_or("customer", "");
        options_.performance_location = settings.string_or("performance_location", "laboratory");
        options_.dut_manufacturer = settings.string_or("dut_manufacturer", "");
        options_.dut_model = settings.string_or("dut_model", "");
        options_.dut_serial = settings.string_or("dut_serial", "");
        options_.item_condition = settings.string_or("item_condition", "");
        options_.date_of_receipt = settings.string_or("date_of_receipt", "");
        options_.issue_date = settings.string_or("issue_date", "");
        traceability_ = settings.string_or("traceability", "");
    }

    void on_result(const triaxcal::run_info& run, const triaxcal::calibration_result& r) override {
        const fs::path file = fs::path(run.output_dir) / "certificate.pdf";
        const triaxcal::lab::lab_info lab =
            triaxcal::lab::load_report_lab(lab_, run.procedure, file, "pdf");
        std::error_code ec;
        fs::create_directories(run.output_dir, ec);
        try {
            triaxcal::pdf::certificate_options o = options_;
            o.traceability = triaxcal::report_support::load_traceability(traceability_, lab, run.bench_id);
            triaxcal::pdf::write_certificate(file, run, r, lab, o);
        } catch (const triaxcal::error& e) {
            throw triaxcal::error(file.string() + ": no certificate written: " + e.what());
        }
    }

    // A run that did not complete gets no certificate: the default on_run_end writes nothing,
    // and the host's report bus says so on the console and in the journal.

private:
    std::string lab_;
    std::string traceability_;  ///< the run's inputs/traceability.json (set by the host); "" none
    triaxcal::pdf::certificate_options options_;
};

}  // namespace

TRIAXCAL_REPORT_PLUGIN("pdf", "1.0.0", pdf_report)
