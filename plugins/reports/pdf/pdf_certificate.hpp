#pragma once
/// The calibration certificate as a PDF (ISO/IEC 17025:2017 §7.8.2.1 and §7.8.4.1): laboratory,
/// customer, unique number on every page with "page n of N", item, method, dates, place,
/// environmental conditions, results with U and k rounded per GUM 7.2.6, traceability, decision
/// rule and statement of conformity when limits were checked, authorisation, a clear end.
#include <filesystem>
#include <string>

#include "lab_info.hpp"
#include "traceability_statement.hpp"
#include "triaxcal/report.hpp"
#include "triaxcal/result.hpp"

namespace triaxcal::pdf {

/// The report settings that shape the certificate (plugin.yaml).
struct certificate_options {
    std::string certificate_number;  ///< "" → lab::certificate_number (as the dcc report's)
    std::string customer;            ///< id in the lab file's customers; "" → its default
    std::string performance_location = "laboratory";
    std::string dut_manufacturer, dut_model, dut_serial;  ///< "" → "not stated"
    std::string item_condition;                           ///< "" → "not stated"
    std::string date_of_receipt;                          ///< "" → "not stated"
    std::string issue_date;  ///< "" → the UTC date the certificate is written
    /// The reference instruments and their certificates (report_support::load_traceability: the
    /// run's traceability record, else the lab file's reference standards of the bench).
    report_support::traceability_statement traceability;
};

struct certificate_summary {
    std::string number;
    int pages = 0;
};

/// Writes `file`. Throws triaxcal::error for what a certificate cannot state (a result without
/// any uncertainty, a value that is not finite, a customer the lab file does not have).
certificate_summary write_certificate(const std::filesystem::path& file, const run_info& run,
                                      const calibration_result& result, const lab::lab_info& lab,
                                      const certificate_options& options);

}  // namespace triaxcal::pdf
