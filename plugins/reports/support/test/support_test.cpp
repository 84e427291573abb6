// The report plugins' shared parts on their own: the lab file loader (every key, the optional
// reference standards, a file refused at its line and column in yaml_check's words), GUM 7.2.6
// rounding at its edges, the plots on a PNG surface, and the records read back for plotting.
#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "gum_rounding.hpp"
#include "lab_info.hpp"
#include "plot.hpp"
#include "records.hpp"
#include "result_plots.hpp"
#include "triaxcal/error.hpp"

using namespace triaxcal;
namespace rs = triaxcal::report_support;
namespace fs = std::filesystem;

namespace {

std::string example_lab() { return std::string(TRIAXCAL_SOURCE_DIR) + "/examples/lab.yaml"; }

std::string message_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(nothing thrown)";
}

}  // namespace

TEST(lab_file, the_example_laboratory_reads_completely) {
    const lab::lab_info l = lab::load_lab_file(example_lab());
    EXPECT_EQ(l.laboratory.name, "Example Vibration Calibration Laboratory");
    EXPECT_EQ(l.laboratory_code, "EVCL-0042");
    EXPECT_EQ(l.laboratory.email, "calibration@vibration-lab.example");
    EXPECT_EQ(l.laboratory.phone, "+49 531 000000");
    EXPECT_EQ(l.laboratory.location.street_no, "12");
    EXPECT_EQ(l.laboratory.location.city, "Braunschweig");
    EXPECT_EQ(l.laboratory.location.country_code, "DE");
    ASSERT_EQ(l.responsible_persons.size(), 2u);
    EXPECT_EQ(l.responsible_persons[0].role, "Head of the laboratory");
    EXPECT_TRUE(l.responsible_persons[0].main_signer);
    EXPECT_FALSE(l.responsible_persons[1].main_signer);
    ASSERT_EQ(l.customers.size(), 2u);
    EXPECT_EQ(l.find_customer("").details.name, "ACME Sensors GmbH");
    EXPECT_EQ(l.find_customer("inhouse").details.location.city, "Braunschweig");
    EXPECT_EQ(l.certificate_prefix, "EVCL");
    EXPECT_NE(message_of([&] { l.find_customer("nobody"); }).find("acme, inhouse"),
              std::string::npos);
}

// A misspelled key is refused at its line and column with the key it was meant to be, and the
// other problems of the file come in the same pass.
TEST(lab_file, a_misspelled_key_is_refused_at_its_line_and_column) {
    const std::string text =
        "format: triaxcal-lab/1\n"
        "laboratory:\n"
        "  name: Lab\n"
        "  emial: lab@example.org\n"
        "  address: {city: Bonn, country_code: de}\n"
        "responsible_persons: [{name: A, role: B}]\n"
        "customers: {c: {name: C, email: c@example.org, address: {city: Bonn, country_code: DE}}}\n"
        "default_customer: d\n"
        "certificate_prefix: LAB\n";
    try {
        lab::parse_lab_file(text, "lab.yaml");
        FAIL() << "a lab file with a misspelled key was accepted";
    } catch (const validation_error& e) {
        const std::string m = e.what();
        EXPECT_NE(
            m.find("lab.yaml:4:3: laboratory.emial: unknown key 'emial'; did you mean 'email'?"),
            std::string::npos)
            << m;
        EXPECT_NE(m.find("lab.yaml:2:1: laboratory.email: missing required key"), std::string::npos)
            << m;
        EXPECT_NE(m.find("lab.yaml:5:39: laboratory.address.country_code: expected an ISO 3166-1"),
                  std::string::npos)
            << m;
        EXPECT_NE(m.find("lab.yaml:8:19: default_customer: \"d\" is not a key of customers"),
                  std::string::npos)
            << m;
    }
}

TEST(lab_file, another_format_and_broken_yaml_are_refused_with_their_place) {
    EXPECT_NE(message_of([] {
                  lab::parse_lab_file("format: triaxcal-dut/1\n", "x.yaml");
              }).find("x.yaml:1:9: format: expected \"triaxcal-lab/1\""),
              std::string::npos);
    EXPECT_NE(
        message_of([] { lab::parse_lab_file("format: [unclosed\n", "y.yaml"); }).find("y.yaml:"),
        std::string::npos);
    EXPECT_NE(message_of([] {
                  lab::load_lab_file("/nonexistent/lab.yaml");
              }).find("/nonexistent/lab.yaml: cannot read the lab file"),
              std::string::npos);
}

TEST(lab_file, reference_standards_are_optional_and_filtered_by_bench) {
    const lab::lab_info l = lab::load_lab_file(example_lab());
    ASSERT_EQ(l.reference_standards.size(), 3u);
    EXPECT_EQ(l.reference_standards[0].identification, "LDV-0001");
    EXPECT_EQ(l.reference_standards[0].calibration_date, "2026-03-02");
    EXPECT_EQ(l.standards_of("sim-lf-bench").size(), 3u);
    const auto other = l.standards_of("another-bench");  // only the one that names no bench
    ASSERT_EQ(other.size(), 1u);
    EXPECT_EQ(other[0]->identification, "INC-0003");

    const std::string base =
        "format: triaxcal-lab/1\n"
        "laboratory: {name: L, email: l@example.org, address: {city: Bonn, country_code: DE}}\n"
        "responsible_persons: [{name: A, role: B}]\n"
        "customers: {c: {name: C, email: c@example.org, address: {city: Bonn, country_code: DE}}}\n"
        "default_customer: c\n"
        "certificate_prefix: LAB\n";
    EXPECT_TRUE(lab::parse_lab_file(base, "old.yaml")
                    .reference_standards.empty());  // a /1 file without them
    const std::string m = message_of([&] {
        lab::parse_lab_file(
            base +
                "reference_standards:\n  - {name: N, identification: I, certificat: C, "
                "calibrated_by: P, due_date: 2027-13-01}\n",
            "new.yaml");
    });
    EXPECT_NE(m.find("new.yaml:8:34: reference_standards[0].certificat: unknown key 'certificat'; "
                     "did you mean 'certificate'?"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("reference_standards[0].certificate: missing required key"), std::string::npos)
        << m;
    EXPECT_NE(
        m.find("reference_standards[0].due_date: expected a date yyyy-mm-dd, got \"2027-13-01\""),
        std::string::npos)
        << m;
}

// GUM 7.2.6: U to two significant digits, the value to the same decimal place. The edges are
// where rounding U adds a digit (0.0996 → 0.10, 9.96 → 10), and a value with more digits than U.
TEST(gum_rounding, two_significant_digits_of_U_and_the_value_to_the_same_place) {
    auto check = [](double v, double U, const char* value, const char* unc) {
        const rs::rounded_result r = rs::round_gum(v, U);
        EXPECT_EQ(r.value, value) << v << " ± " << U;
        EXPECT_EQ(r.uncertainty, unc) << v << " ± " << U;
    };
    check(1.012036, 0.0019, "1.0120", "0.0019");
    check(1.012036, 0.0018972, "1.0120", "0.0019");
    check(0.5, 0.0996, "0.50", "0.10");
    check(3.14159, 0.0996, "3.14", "0.10");
    check(123.456, 9.96, "123", "10");
    check(123.456, 9.94, "123.5", "9.9");
    check(-0.98709999999999998, 0.0022, "-0.9871", "0.0022");
    check(0.00001, 0.0011, "0.0000", "0.0011");  // not "-0.0000" for a tiny negative either
    check(-0.00001, 0.0011, "0.0000", "0.0011");
    check(12345.6, 1234, "12300", "1200");  // U of 1200: the value to the hundreds
    check(98.76, 0.01, "98.760", "0.010");
    check(-4.1, 0.23456, "-4.10", "0.23");
    EXPECT_NE(message_of([] { rs::round_gum(1, 0); }).find("U > 0"), std::string::npos);
    EXPECT_NE(message_of([] { rs::round_gum(1, std::nan("")); }).find("U > 0"), std::string::npos);
    EXPECT_NE(message_of([] { rs::round_gum(std::nan(""), 0.1); }).find("cannot state"),
              std::string::npos);
}

namespace {

/// Pixels of a PNG surface exactly of colour c (the series colours are opaque, so the inside of
/// a marker is exactly its colour).
int count_colour(cairo_surface_t* s, const plot::rgb& c) {
    cairo_surface_flush(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const auto byte = [](double v) { return static_cast<int>(std::lround(v * 255)); };
    int n = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const auto px = *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x);
            const int r = (px >> 16) & 0xff, g = (px >> 8) & 0xff, b = px & 0xff;
            n += std::abs(r - byte(c.r)) <= 1 && std::abs(g - byte(c.g)) <= 1 &&
                 std::abs(b - byte(c.b)) <= 1;
        }
    return n;
}

calibration_result three_points() {
    calibration_result r;
    r.unit = "m/s^2 per m/s^2";
    for (double f : {0.2, 1.0, 5.0}) {
        calibration_point p;
        p.frequency_hz = f;
        point_uncertainty u;
        for (int i = 0; i < 3; ++i) {
            p.sensitivity[i][i] = 1.0 + 0.01 * i - 0.001 * f;
            p.phase_deg[i][i] = -0.5 * f;
            u.main[i] = axis_uncertainty{0.001, 0, 2, 0.002};
            u.phase[i] = phase_uncertainty{0.05, 0, 2, 0.1};
        }
        p.sensitivity[0][1] = 0.01;
        p.uncertainty = u;
        r.points.push_back(p);
    }
    return r;
}

}  // namespace

// The figures drawn on a PNG surface: each series shows in its own colour, nothing else does.
TEST(plots, each_series_is_drawn_in_its_colour) {
    const calibration_result a = three_points();
    calibration_result b = a;
    for (auto& p : b.points) *p.sensitivity[0][0] += 0.003;
    const auto fig = rs::main_sensitivity_figure({{"run a", &a}, {"run b", &b}});
    ASSERT_TRUE(fig.has_value());
    EXPECT_EQ(fig->charts.size(), 3u);
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 700, 900);
    cairo_t* cr = cairo_create(s);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    plot::draw(cr, *fig, 0, 0, 700, 900);
    cairo_destroy(cr);
    // Two series: two colours with markers (3 charts × 3 points × ~36 px each), a third absent.
    EXPECT_GT(count_colour(s, plot::colour(0)), 3 * 3 * 20);
    EXPECT_GT(count_colour(s, plot::colour(1)), 3 * 3 * 20);
    EXPECT_EQ(count_colour(s, plot::colour(2)), 0);
    cairo_surface_destroy(s);

    const auto response = rs::frequency_response_figure(a);
    ASSERT_TRUE(response.has_value());
    EXPECT_EQ(response->charts.size(), 2u);
    EXPECT_EQ(response->charts[1].lines.size(), 3u);
    ASSERT_TRUE(response->charts[1].lines[0].points[0].error.has_value());
    EXPECT_EQ(*response->charts[1].lines[0].points[0].error, 0.1);  // the phase's U
    const auto transverse = rs::transverse_figure(a);
    ASSERT_TRUE(transverse.has_value());
    ASSERT_EQ(transverse->charts[0].lines.size(), 1u);  // S_xy only
    EXPECT_NEAR(transverse->charts[0].lines[0].points[0].y, 100 * 0.01 / (1.01 - 0.0002), 1e-12);

    const std::string svg = plot::to_svg(*fig, 600, 700, "fig1-");
    EXPECT_EQ(svg.find("<?xml"), std::string::npos);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_EQ(svg.find("id=\"glyph"), std::string::npos);  // every id prefixed
    EXPECT_NE(svg.find("id=\"fig1-"), std::string::npos);
}

TEST(records, index_and_csv_read_back_and_a_bad_row_is_refused_at_its_line) {
    const rs::record_index index = rs::parse_record_index(
        "format: triaxcal-recordset/3\n"
        "dut: {id: D, output: {kind: digital, unit: m/s^2}}\n"
        "records:\n"
        "  - {file: records/0001.csv, bytes: 10, frequency_hz: 0.5, mounting_index: 1, repeat: 2}\n"
        "  - {file: records/0002.csv, frequency_hz: 2, synchronized: false, dut_file: "
        "records/0002-dut.csv}\n",
        "recordset.yaml");
    EXPECT_EQ(index.dut_unit, "m/s^2");
    ASSERT_EQ(index.records.size(), 2u);
    EXPECT_EQ(index.records[0].frequency_hz, 0.5);
    EXPECT_EQ(index.records[0].mounting_index, 1);
    EXPECT_EQ(index.records[0].repeat, 2);
    EXPECT_EQ(index.records[0].bytes, 10u);
    EXPECT_FALSE(index.records[1].synchronized);
    EXPECT_NE(message_of([] {
                  rs::parse_record_index("records:\n  - {file: a.csv, frequency_hz: -1}\n",
                                         "r.yaml");
              }).find("r.yaml:2:33: records[0].frequency_hz: expected a number > 0"),
              std::string::npos);

    const rs::record_columns c =
        rs::parse_record_csv("t_s,ref,x,y,z\n0,1,2,3,4\n0.1,1,2.5,3,4\n0.2,1,2,3,-4e-3\n", "a.csv");
    ASSERT_EQ(c.t.size(), 3u);
    EXPECT_EQ(c.dut[0][1], 2.5);
    EXPECT_EQ(c.dut[2][2], -4e-3);
    EXPECT_NE(message_of([] {
                  rs::parse_record_csv("t_s,x,y,z\n0,1,2,3\n0,1,x,3\n", "b.csv");
              }).find("b.csv:3: column y: expected a number"),
              std::string::npos);

    // A record named outside the run's directory is not read.
    const fs::path dir =
        fs::temp_directory_path() / ("triaxcal-support-" + std::to_string(getpid()));
    fs::create_directories(dir / "run");
    std::ofstream(dir / "secret.csv") << "t_s,x,y,z\n0,1,2,3\n";
    rs::record_entry outside{"../secret.csv", 1, 0, 0, true, "", 0};
    EXPECT_NE(message_of([&] { rs::read_record(dir / "run", outside); }).find("refused"),
              std::string::npos);
    fs::create_symlink(dir / "secret.csv", dir / "run" / "link.csv");
    rs::record_entry linked{"link.csv", 1, 0, 0, true, "", 0};
    EXPECT_NE(message_of([&] { rs::read_record(dir / "run", linked); }).find("leads outside"),
              std::string::npos);
    fs::remove_all(dir);

    // The fitted sine of an exact record: residuals at rounding level.
    rs::record_trace t;
    t.frequency_hz = 2;
    t.unit = "m/s^2";
    for (int n = 0; n < 500; ++n) {
        t.t.push_back(n * 0.001);
        t.y.push_back(0.3 * std::cos(2 * M_PI * 2 * n * 0.001 + 0.4) + 0.05);
    }
    const plot::figure f = rs::record_figure(t);
    ASSERT_EQ(f.charts.size(), 2u);
    for (const auto& p : f.charts[1].lines[0].points) EXPECT_LT(std::fabs(p.y), 1e-12);
}

// Degenerate data draws, never hangs: one point, a constant, a range far below the values'
// resolution; and the PNG written is a PNG of the size asked for.
TEST(plots, degenerate_ranges_draw_and_the_png_is_written) {
    plot::figure f;
    plot::chart c;
    c.title = "degenerate";
    c.x_label = "frequency / Hz";
    c.y_label = "S / 1";
    c.log_x = true;
    plot::series one{"one point", {{2, 1, std::nullopt}}, plot::colour(0)};
    plot::series flat{
        "tiny range", {{1, 1e6, 1e-12}, {3, 1e6 + 1e-12, std::nullopt}}, plot::colour(1)};
    plot::series bad{
        "not finite", {{1, std::nan(""), std::nullopt}, {0, 2, std::nullopt}}, plot::colour(2)};
    c.lines = {one, flat, bad};
    f.charts = {c};
    const fs::path png =
        fs::temp_directory_path() / ("triaxcal-plot-" + std::to_string(getpid()) + ".png");
    plot::write_png(f, 640, 360, png);
    cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
    ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    EXPECT_EQ(cairo_image_surface_get_width(s), 640);
    EXPECT_EQ(cairo_image_surface_get_height(s), 360);
    EXPECT_GT(count_colour(s, plot::colour(0)), 20);  // the one point's marker
    cairo_surface_destroy(s);
    fs::remove(png);
    EXPECT_NE(message_of([&] { plot::write_png(f, 60, 30, png); }).find("no room for the chart"),
              std::string::npos);
}

// The decimal year of a run's time: the fraction of its own year (365 or 366 days) elapsed.
TEST(result_plots, decimal_year_is_the_fraction_of_the_year_elapsed) {
    using triaxcal::report_support::decimal_year;
    EXPECT_DOUBLE_EQ(*decimal_year("2026-01-01T00:00:00Z"), 2026.0);
    EXPECT_DOUBLE_EQ(*decimal_year("2026-07-02T12:00:00Z"), 2026.0 + 182.5 / 365);
    EXPECT_DOUBLE_EQ(*decimal_year("2024-12-31T00:00:00Z"), 2024.0 + 365.0 / 366);  // a leap year
    EXPECT_FALSE(decimal_year("2026-07-02"));
    EXPECT_FALSE(decimal_year("2026-07-02T12:00:00+01:00"));
    EXPECT_FALSE(decimal_year(""));
}
