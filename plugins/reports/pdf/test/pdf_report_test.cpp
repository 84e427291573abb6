// The pdf plugin as the host loads it: certificates from hand-built results and from a real run
// on the simulated bench, read back with poppler-utils — pdfinfo's page count, and pdftotext
// finding the certificate number and "page n of N" on every page and every value with its U
// exactly as GUM 7.2.6 rounds the results; and what it must refuse, with no file left behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "gum_rounding.hpp"
#include "registry/registry.hpp"
#include "report_text.hpp"
#include "result_plots.hpp"
#include "sample_results.hpp"
#include "triaxcal/error.hpp"
#include "triaxcal/results_json.hpp"

namespace fs = std::filesystem;
using namespace triaxcal;
namespace rs = triaxcal::report_support;

namespace {

const fs::path source_dir(TRIAXCAL_SOURCE_DIR);

fs::path fresh_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir =
        fs::temp_directory_path() / ("triaxcal-pdf-" + std::to_string(getpid())) / info->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string read(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string lab() { return (source_dir / "examples/lab.yaml").string(); }

std::shared_ptr<report> make_pdf(const std::map<std::string, std::string>& settings) {
    static registry::plugin_registry plugins(
        {fs::path(TRIAXCAL_BINARY_DIR) / TRIAXCAL_PLUGIN_SUBDIR / "pdf"});
    parameter_map m;
    for (const auto& [k, v] : settings) m.set(k, v);
    return plugins.make_report("pdf", m);
}

/// Output of a command, and its exit status.
std::string run_command(const std::string& cmd, int& status) {
    const fs::path out =
        fs::temp_directory_path() / ("triaxcal-pdf-cmd-" + std::to_string(getpid()));
    const int raw = std::system((cmd + " > '" + out.string() + "' 2>&1").c_str());
    status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::string text = read(out);
    fs::remove(out);
    return text;
}

int page_count(const fs::path& pdf) {
    int status = 0;
    const std::string info = run_command("pdfinfo '" + pdf.string() + "'", status);
    EXPECT_EQ(status, 0) << info;
    std::smatch m;
    if (!std::regex_search(info, m, std::regex(R"(Pages:\s+(\d+))"))) return 0;
    return std::stoi(m[1].str());
}

/// pdftotext -layout, one string per page.
std::vector<std::string> pages_text(const fs::path& pdf) {
    int status = 0;
    const std::string text =
        run_command("pdftotext -layout -enc UTF-8 '" + pdf.string() + "' -", status);
    EXPECT_EQ(status, 0) << text;
    std::vector<std::string> pages;
    std::size_t a = 0;
    for (std::size_t b; (b = text.find('\f', a)) != std::string::npos; a = b + 1)
        pages.push_back(text.substr(a, b - a));
    if (a < text.size() && text.find_first_not_of(" \n", a) != std::string::npos)
        pages.push_back(text.substr(a));
    return pages;
}

std::string quote(const std::string& s) {
    return std::regex_replace(s, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)");
}

/// Every page carries the number and "page n of N"; the document has N pages.
void expect_numbered_pages(const fs::path& pdf, const std::string& number,
                           const std::vector<std::string>& pages) {
    const int n = page_count(pdf);
    ASSERT_EQ(static_cast<int>(pages.size()), n);
    for (int p = 0; p < n; ++p) {
        EXPECT_NE(pages[p].find("No. " + number), std::string::npos) << "page " << p + 1;
        EXPECT_NE(pages[p].find("page " + std::to_string(p + 1) + " of " + std::to_string(n)),
                  std::string::npos)
            << "page " << p + 1;
    }
}

/// Every main sensitivity (and its phase) and every transverse entry of `r`, as a table row:
/// frequency, quantity, the value and U rounded per GUM 7.2.6, and k.
int expect_states_results(const std::string& text, const calibration_result& r) {
    int found = 0;
    for (const auto& p : r.points)
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                const auto e = rs::entry(p, i, j);
                if (!e) continue;
                const rs::stated_text t = rs::state(*e);
                std::string row = quote(rs::plain_text(p.frequency_hz)) + R"(\s+S_)" +
                                  rs::axis_name(i) + rs::axis_name(j) + R"(\s+)" + quote(t.value) +
                                  R"(\s+)" + quote(t.expanded) + R"(\s+)" +
                                  quote(t.coverage_factor);
                if (i == j)
                    if (const auto ph = rs::main_phase(p, i)) {
                        const rs::stated_text pt = rs::state(*ph, 3);
                        row += R"(\s+)" + quote(pt.value) + R"(\s+)" + quote(pt.expanded) +
                               R"(\s+)" + quote(pt.coverage_factor);
                    }
                const bool stated = std::regex_search(text, std::regex(row));
                EXPECT_TRUE(stated) << "not stated: " << row;
                found += stated;
            }
    return found;
}

std::string refusal(const std::map<std::string, std::string>& settings, const run_info& run,
                    const calibration_result& r) {
    try {
        make_pdf(settings)->on_result(run, r);
    } catch (const error& e) {
        return e.what();
    }
    return "(nothing thrown)";
}

}  // namespace

TEST(pdf_report, the_certificate_numbers_every_page_and_states_every_value_as_rounded) {
    const fs::path dir = fresh_dir();
    const run_info run = triaxcal::report_testing::certificate_run(dir / "run");
    const calibration_result r = triaxcal::report_testing::certificate_result(20);  // 20 frequencies: the tables run over pages
    make_pdf({{"lab", lab()},
              {"dut_manufacturer", "ACME"},
              {"dut_serial", "SN 42"},
              {"issue_date", "2026-12-14"},
              {"date_of_receipt", "2026-12-10"},
              {"item_condition", "no visible damage"}})
        ->on_result(run, r);
    const fs::path pdf = dir / "run" / "certificate.pdf";
    ASSERT_TRUE(fs::exists(pdf));
    const std::vector<std::string> pages = pages_text(pdf);
    ASSERT_GE(pages.size(), 4u);
    const std::string number = "EVCL-MEMS__SIM____0001-20261213T140509Z";
    expect_numbered_pages(pdf, number, pages);
    std::string all;
    for (const auto& p : pages) all += p;
    EXPECT_EQ(expect_states_results(all, r), 20 * 9);
    // The example values: 1.012036 ± 0.0019 is stated 1.0120 ± 0.0019; the phase −0.35 ± 0.123 as
    // −0.35 ± 0.12.
    EXPECT_TRUE(std::regex_search(
        all, std::regex(R"(0\.2\s+S_xx\s+1\.0120\s+0\.0019\s+2\.04\s+-0\.35\s+0\.12\s+2\.05)")));
    // A table running onto the next page repeats its header there.
    int headers = 0;
    for (const auto& p : pages)
        headers += std::regex_search(p, std::regex(R"(f / Hz\s+quantity\s+S\s+U\s+k)"));
    EXPECT_GE(headers, 3);

    // ISO/IEC 17025 7.8.2.1 / 7.8.4.1 content.
    for (const char* s : {"Calibration Certificate",
                          "Example Vibration Calibration Laboratory",
                          "Teststrasse 12, 38100 Braunschweig, DE",
                          "ACME Sensors GmbH",
                          "MEMS <SIM> & 0001",
                          "SN 42",
                          "no visible damage",
                          "2026-12-10",
                          "2026-12-13",
                          "2026-12-14",
                          "matrix-lsq (Method 3)",
                          "sim-lf-bench",
                          "23.04 (22.98 to 23.11) °C",
                          "45.1 (44.8 to 45.6) %",
                          "coverage probability of 95.45 %",
                          "LDV-0001",
                          "PTB-1.71-2026-0815",
                          "DAQ-0007",
                          "INC-0003",
                          "guarded acceptance, guard band w = 1·U",
                          "S_xy/S_yy",
                          "The results relate only to the item calibrated",
                          "Dr. Erika Beispiel",
                          "authorising signatory",
                          "Max Muster",
                          "End of certificate"})
        EXPECT_NE(all.find(s), std::string::npos) << s;
    EXPECT_NE(pages.back().find("End of certificate " + number),
              std::string::npos);            // a clear end, on the last page
    if (!HasFailure()) fs::remove_all(dir);  // a failed test leaves its files to look at
}

TEST(pdf_report, a_run_that_did_not_complete_gets_no_certificate) {
    const fs::path dir = fresh_dir();
    const run_info run = triaxcal::report_testing::certificate_run(dir / "run");
    const calibration_result partial = triaxcal::report_testing::certificate_result(2, false);
    run_end end;
    end.status = "aborted";
    end.reason = "interrupted by the operator";
    end.partial = &partial;
    testing::internal::CaptureStderr();
    make_pdf({{"lab", lab()}})->on_run_end(run, end);
    // Nothing written and nothing said by the plugin: the host's report bus says it.
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    EXPECT_FALSE(fs::exists(dir / "run" / "certificate.pdf"));
    EXPECT_TRUE(!fs::exists(dir / "run") || fs::is_empty(dir / "run"));
    if (!HasFailure()) fs::remove_all(dir);  // a failed test leaves its files to look at
}

// No lab file (no setting, no bench lab:, no --lab): refused, naming the three ways to give one.
TEST(pdf_report, without_a_lab_file_no_certificate_is_written) {
    const fs::path dir = fresh_dir();
    const run_info run = triaxcal::report_testing::certificate_run(dir / "run");
    try {
        make_pdf({})->on_result(run, triaxcal::report_testing::certificate_result(2, true));
        ADD_FAILURE() << "not refused";
    } catch (const triaxcal::error& e) {
        EXPECT_NE(std::string(e.what()).find("cannot write: no lab file"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir / "run" / "certificate.pdf"));
    if (!HasFailure()) fs::remove_all(dir);
}

TEST(pdf_report, a_result_without_uncertainty_or_with_a_nan_is_refused_and_no_file_is_written) {
    const fs::path dir = fresh_dir();
    const run_info run = triaxcal::report_testing::certificate_run(dir / "run");
    const fs::path pdf = dir / "run" / "certificate.pdf";
    calibration_result r = triaxcal::report_testing::certificate_result(3, false);
    r.points[2].uncertainty.reset();
    std::string m = refusal({{"lab", lab()}}, run, r);
    EXPECT_NE(m.find("S_xx at 16 Hz has no uncertainty evaluation"), std::string::npos) << m;
    EXPECT_FALSE(fs::exists(pdf));

    r = triaxcal::report_testing::certificate_result(3, false);
    r.points[1].sensitivity[2][2] = std::nan("");
    m = refusal({{"lab", lab()}}, run, r);
    EXPECT_NE(m.find("S_zz at 2 Hz: cannot state a value of nan"), std::string::npos) << m;
    EXPECT_FALSE(fs::exists(pdf));

    m = refusal({{"lab", lab()}, {"customer", "nobody"}}, run, triaxcal::report_testing::certificate_result(2, false));
    EXPECT_NE(m.find("no customer \"nobody\""), std::string::npos) << m;
    EXPECT_FALSE(fs::exists(pdf));
    if (!HasFailure()) fs::remove_all(dir);  // a failed test leaves its files to look at
}

// A real run: the shipped Method 3 procedure on the simulated bench with the pdf report; every
// value of its results.json is on the certificate as GUM 7.2.6 rounds it.
TEST(pdf_report, a_method3_run_writes_a_certificate_of_its_results) {
    const fs::path dir = fresh_dir();
    std::string procedure = read(source_dir / "procedures/method3-matrix.yaml");
    const std::string examples = "../examples/";
    for (std::size_t at; (at = procedure.find(examples)) != std::string::npos;)
        procedure.replace(at, examples.size(), (source_dir / "examples").string() + "/");
    const std::size_t reports = procedure.find("\nreports:");
    ASSERT_NE(reports, std::string::npos);
    procedure.replace(
        reports + 1, procedure.find('\n', reports + 1) - reports - 1,
        "reports: [json, {format: pdf, settings: {lab: lab.yaml, dut_model: simulated sensor}}]");
    std::ofstream(dir / "procedure.yaml") << procedure;
    fs::copy_file(lab(), dir / "lab.yaml");
    const fs::path out = dir / "out";
    int status = 0;
    const std::string log = run_command(std::string("'") + TRIAXCAL_EXE + "' run '" +
                                            (dir / "procedure.yaml").string() +
                                            "' --yes --quiet --out '" + out.string() + "'",
                                        status);
    ASSERT_TRUE(status == 0 || status == 1) << log;
    const fs::path pdf = out / "certificate.pdf";
    ASSERT_TRUE(fs::exists(pdf)) << log;
    const results_document results = read_results_file(out / "results.json");
    const std::vector<std::string> pages = pages_text(pdf);
    std::string stamp = results.run.started_utc.substr(0, 19);
    std::erase(stamp, '-');
    std::erase(stamp, ':');
    expect_numbered_pages(pdf, "EVCL-" + results.result.dut_id + "-" + stamp + "Z", pages);
    std::string all;
    for (const auto& p : pages) all += p;
    EXPECT_EQ(expect_states_results(all, results.result),
              9 * static_cast<int>(results.result.points.size()));
    EXPECT_NE(all.find("simulated sensor"), std::string::npos);
    if (!HasFailure()) fs::remove_all(dir);  // a failed test leaves its files to look at
}
