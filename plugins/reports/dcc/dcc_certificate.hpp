#pragma once
/// A PTB Digital Calibration Certificate (DCC 3.1.2 with D-SI 2.1.0) of one calibration result:
/// administrative data from the lab file and the run, measurement results as D-SI lists.
#include <filesystem>
#include <string>
#include <string_view>

#include "lab_info.hpp"
#include "traceability_statement.hpp"
#include "triaxcal/report.hpp"
#include "triaxcal/result.hpp"

namespace triaxcal::dcc {

/// The report settings that shape the certificate (plugin.yaml).
struct certificate_options {
    std::string certificate_number;       ///< "" → derived by certificate_number()
    std::string customer;                 ///< id in the lab file's customers; "" → its default
    std::string performance_location = "laboratory";
    std::string dut_manufacturer;         ///< "" → "not stated"
    std::string dut_model;                ///< "" → not written
    std::string dut_serial;               ///< "" → not written
    /// The reference instruments and their certificates, written as dcc:measuringEquipments
    /// (report_support::load_traceability); none written when it lists none.
    report_support::traceability_statement traceability;
};

/// The D-SI unit of a results unit ("V per m/s^2" → "\volt\second\tothe{2}\metre\tothe{-1}").
/// Throws triaxcal::error naming the unit when it is not one this writer can map.
std::string dsi_sensitivity_unit(const std::string& results_unit);

/// The certificate number the pdf certificate of the same run also carries (lab_info.hpp).
using lab::certificate_number;

/// The certificate's XML text (UTF-8), written with libxml2's xmlTextWriter. Throws
/// triaxcal::error for what a DCC cannot state: a non-finite value (naming the quantity and the
/// frequency), an unknown unit, a coverage factor below 1, a missing coverage probability.
std::string write_certificate(const run_info& run, const calibration_result& result,
                              const lab::lab_info& lab, const certificate_options& options);

/// Validates `xml` against `<schema_dir>/dcc.xsd` (which imports SI_Format.xsd beside it) with
/// libxml2, offline: nothing is fetched from the network. Throws triaxcal::error with the first
/// schema message ("line 12: Element '…': …") when the document does not validate, or when the
/// schema cannot be read.
void validate_certificate(std::string_view xml, const std::filesystem::path& schema_dir);

}  // namespace triaxcal::dcc
