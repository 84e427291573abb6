// The html plugin as the host loads it: pages from hand-built results (one run, several runs, a
// run that did not complete) and from a real run on the simulated bench, each rendered in
// headless Chromium — no request but the page itself, no console message, plots that are not
// blank and hold the expected number of series — and read for what it must say, escaped.
#include <gtest/gtest.h>
#include <unistd.h>

#include "gum_rounding.hpp"
#include "html_test_support.hpp"
#include "registry/registry.hpp"
#include "sample_results.hpp"
#include "triaxcal/error.hpp"
#include "triaxcal/results_json.hpp"

namespace fs = std::filesystem;
using namespace triaxcal;

namespace {

const fs::path source_dir(TRIAXCAL_SOURCE_DIR);

fs::path fresh_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir =
        fs::temp_directory_path() / ("triaxcal-html-" + std::to_string(getpid())) / info->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::shared_ptr<report> make_html(const std::map<std::string, std::string>& settings = {}) {
    static registry::plugin_registry plugins(
        {fs::path(TRIAXCAL_BINARY_DIR) / TRIAXCAL_PLUGIN_SUBDIR / "html"});
    parameter_map m;
    for (const auto& [k, v] : settings) m.set(k, v);
    return plugins.make_report("html", m);
}

/// Nothing in the page can make a browser fetch anything: no URL of any scheme but the SVGs'
/// own fragment references, no stylesheet link, no script, no external image or font.
void expect_self_contained(const std::string& html) {
    // The SVGs' namespace declarations name the namespace; they are not fetched. Anything else
    // that looks like a URL is.
    std::string stripped = html;
    for (const std::string ns :
         {"xmlns=\"http://www.w3.org/2000/svg\"", "xmlns:xlink=\"http://www.w3.org/1999/xlink\""})
        for (std::size_t at; (at = stripped.find(ns)) != std::string::npos;)
            stripped.erase(at, ns.size());
    EXPECT_EQ(stripped.find("http://"), std::string::npos);
    EXPECT_EQ(stripped.find("https://"), std::string::npos);
    EXPECT_EQ(html.find("<link"), std::string::npos);
    EXPECT_EQ(html.find("<script"), std::string::npos);
    EXPECT_EQ(html.find("<img"), std::string::npos);
    EXPECT_EQ(html.find("<iframe"), std::string::npos);
    EXPECT_EQ(html.find("@import"), std::string::npos);
    EXPECT_EQ(html.find("@font-face"), std::string::npos);
    // Every url(…) and href="…" is a fragment of the page itself (the SVGs' glyphs and clips).
    for (const std::string open : {"url(", "href=\""})
        for (std::size_t at = 0; (at = html.find(open, at)) != std::string::npos; at += open.size())
            EXPECT_EQ(html[at + open.size()], '#') << html.substr(at, 60);
}

/// The page renders with no network request of its own and no console message. (That the log
/// shows a page's requests is checked by the test a_page_that_fetches_is_caught.)
void expect_renders_offline(const fs::path& page, const fs::path& png, int height = 1400) {
    const html_test::rendering r = html_test::render(page, png, 1100, height);
    EXPECT_EQ(r.status, 0);
    ASSERT_TRUE(fs::exists(png));
    for (const auto& url : r.requests)
        EXPECT_TRUE(html_test::browser_service_host(html_test::host_of(url)))
            << "the page requested " << url;
    for (const auto& line : r.console) ADD_FAILURE() << "console: " << line;
    EXPECT_GT(html_test::count(png, {1, 1, 1}).non_white, 20000) << "the page is blank";
}

/// The figure `id` alone in a screenshot: not blank, and exactly `series` of the palette's
/// colours drawn (each with at least `min_pixels`: markers of every point, lines).
void expect_figure_series(const fs::path& page, const std::string& id, int series,
                          const fs::path& dir, long min_pixels = 150) {
    const fs::path alone = html_test::only_element(page, id, dir / (id + ".html"));
    const fs::path png = dir / (id + ".png");
    const html_test::rendering r = html_test::render(alone, png, 1000, 1100);
    ASSERT_EQ(r.status, 0);
    ASSERT_TRUE(fs::exists(png));
    EXPECT_GT(html_test::count(png, {1, 1, 1}).non_white, 5000) << id << " is blank";
    EXPECT_EQ(html_test::series_colours(png, min_pixels), series) << id;
}

}  // namespace

// The control of the offline check: a page that fetches an image and logs to the console is
// seen doing both, so a report that did either could not pass.
TEST(html_report, a_page_that_fetches_is_caught) {
    const fs::path dir = fresh_dir();
    std::ofstream(dir / "fetch.html")
        << "<!DOCTYPE html><html><head></head><body><img src=\"http://127.0.0.1:9/x.png\">"
           "<script>console.error('boom')</script></body></html>";
    const html_test::rendering r =
        html_test::render(dir / "fetch.html", dir / "fetch.png", 400, 300);
    EXPECT_EQ(r.status, 0);
    bool fetched = false;
    for (const auto& url : r.requests) fetched = fetched || url == "http://127.0.0.1:9/x.png";
    EXPECT_TRUE(fetched);
    ASSERT_EQ(r.console.size(), 1u);
    EXPECT_NE(r.console[0].find("boom"), std::string::npos);
    if (!HasFailure()) fs::remove_all(dir);  // a failed test leaves its files to look at
}

TEST(html_report, one_run_states_its_results_escaped_and_renders_offline_with_its_plots) {
    const fs::path dir = fresh_dir();
    const run_info run = triaxcal::report_testing::certificate_run(dir / "run");
    const calibration_result r = triaxcal::report_testing::certificate_result(4);
    triaxcal::report_testing::certificate_record_set(run.output_dir, r);
    make_html({{"records", "ends"}})->on_result(run, r);
    const fs::path page = dir / "run" / "report.html";
    ASSERT_TRUE(fs::exists(page));
    const std::string html = html_test::read(page);
    expect_self_contained(html);

    // Every text escaped: the DUT id and the note with '<' and '&' never appear raw.
    EXPECT_EQ(html.find("MEMS <SIM>"), std::string::npos);
    EXPECT_NE(html.find("MEMS &lt;SIM&gt; &amp; 0001"), std::string::npos);
    EXPECT_NE(html.find("&lt;stroke &amp; velocity limits&gt;"), std::string::npos);
    // Main sensitivities rounded per GUM 7.2.6, with k; the phase with its U.
    for (int n = 0; n < 4; ++n)
        EXPECT_NE(
            html.find("<td class=\"num\">" + report_support::fixed_text(1.012036 + n * 1e-4, 4) +
                      "</td><td class=\"num\">0.0019</td><td class=\"num\">2.04</td>"),
            std::string::npos)
            << n;
    EXPECT_NE(
        html.find(
            "<td class=\"num\">-0.35</td><td class=\"num\">0.12</td><td class=\"num\">2.05</td>"),
        std::string::npos);
    // The matrix with transverse entries, the budget rows and totals, the decision and conformity.
    EXPECT_NE(html.find("0.0123 ± 0.0016 (k = 2.11)"), std::string::npos);
    EXPECT_NE(html.find("<td>reference vibrometer</td><td>type-b</td><td>normal</td>"),
              std::string::npos);
    EXPECT_NE(html.find("<td class=\"num\">0.0500</td>"), std::string::npos);  // 0.0005 as %
    EXPECT_NE(html.find("expanded uncertainty U = k·u_c / %"), std::string::npos);
    EXPECT_NE(html.find("guarded-acceptance"), std::string::npos);
    EXPECT_NE(html.find("w = 1·U"), std::string::npos);
    EXPECT_NE(html.find("<td>S_xy/S_yy</td>"), std::string::npos);
    EXPECT_NE(html.find("23.04 (22.98 to 23.11)"), std::string::npos);
    EXPECT_EQ(html.find("PARTIAL"), std::string::npos);
    // Figures: main, response, transverse, and the records at the two ends of the frequencies.
    for (const char* id :
         {"run1-main", "run1-response", "run1-transverse", "run1-record1", "run1-record2"})
        EXPECT_NE(html.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
    EXPECT_EQ(html.find("id=\"run1-record3\""), std::string::npos);

    expect_renders_offline(page, dir / "page.png");
    expect_figure_series(page, "run1-main", 1, dir);         // one run: one series per axis chart
    expect_figure_series(page, "run1-response", 3, dir);     // x, y, z
    expect_figure_series(page, "run1-transverse", 6, dir);   // the six S_ij/S_jj
    expect_figure_series(page, "run1-record1", 3, dir, 60);  // samples, fitted sine, residuals
    if (!HasFailure()) fs::remove_all(dir);  // a failed test leaves its files to look at
}

TEST(html_report, several_runs_are_compared_with_en_in_one_figure) {
    const fs::path dir = fresh_dir();
    std::vector<run_record> runs(3);
    for (int n = 0; n < 3; ++n) {
        runs[n].run = triaxcal::report_testing::certificate_run(dir / ("run" + std::to_string(n)));
        runs[n].result = triaxcal::report_testing::certificate_result(4, false);
        runs[n].run.method = runs[n].result.method = n == 0   ? "matrix-lsq"
                                                     : n == 1 ? "axis-by-axis"
                                                              : "tilted-clamp";
    }
    for (auto& p : runs[1].result.points)
        *p.sensitivity[0][0] += 0.0019;  // E_n ≈ 1/√2 against run 1
    for (auto& p : runs[2].result.points)
        *p.sensitivity[0][0] += 0.0060;  // E_n ≈ 2.2 against run 1
    make_html()->on_runs(runs, (dir / "compare").string());
    const fs::path page = dir / "compare" / "report.html";
    ASSERT_TRUE(fs::exists(page));
    const std::string html = html_test::read(page);
    expect_self_contained(html);
    EXPECT_NE(html.find("3 runs compared"), std::string::npos);
    // E_n as compare computes it: 3 pairs × 4 frequencies × 3 axes.
    std::size_t rows = 0;
    for (std::size_t at = 0; (at = html.find("compatible</td></tr>", at)) != std::string::npos;
         ++at)
        ++rows;
    EXPECT_EQ(rows, 3u * 4u * 3u);
    // U = expanded_relative·|S|: the shifted runs' U grows with their S.
    const double s1 = 1.012036, U1 = 0.0019;
    auto en = [&](double d) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.3f", d / std::hypot(U1, U1 * (s1 + d) / s1));
        return std::string(buf);
    };
    EXPECT_EQ(en(0.0019), "0.706");
    EXPECT_NE(html.find("<td>S_xx</td><td class=\"num\">1.0120 ± 0.0019</td><td "
                        "class=\"num\">1.0139 ± 0.0019</td><td class=\"num\">" +
                        en(0.0019) + "</td><td class=\"verdict-pass\">compatible</td>"),
              std::string::npos);
    EXPECT_NE(html.find("<td class=\"num\">1.0180 ± 0.0019</td><td class=\"num\">" + en(0.0060) +
                        "</td><td class=\"verdict-fail\">NOT compatible</td>"),
              std::string::npos);
    expect_renders_offline(page, dir / "page.png");
    expect_figure_series(page, "compare-main", 3, dir);  // one series per run
    EXPECT_EQ(html.find("compare-history"), std::string::npos) << "runs of one day: no history";
    if (!HasFailure()) fs::remove_all(dir);  // a failed test leaves its files to look at
}

// Calibrations of one DUT over the years (`triaxcal history ASSET --report html`): the page
// adds each S_ii against the date of its calibration, one series per frequency.
TEST(html_report, runs_of_different_dates_get_a_history_figure) {
    const fs::path dir = fresh_dir();
    const char* dates[3] = {"2024-06-03T09:00:00Z", "2025-06-10T10:30:00Z", "2026-12-13T16:40:00Z"};
    std::vector<run_record> runs(3);
    for (int n = 0; n < 3; ++n) {
        runs[n].run = triaxcal::report_testing::certificate_run(dir / ("run" + std::to_string(n)));
        runs[n].run.started_utc = runs[n].run.finished_utc = dates[n];
        runs[n].result = triaxcal::report_testing::certificate_result(4, false);
        for (auto& p : runs[n].result.points) *p.sensitivity[0][0] += 0.001 * n;  // a drift
    }
    make_html()->on_runs(runs, (dir / "history").string());
    const fs::path page = dir / "history" / "report.html";
    ASSERT_TRUE(fs::exists(page));
    const std::string html = html_test::read(page);
    expect_self_contained(html);
    EXPECT_NE(html.find("<h2>History</h2>"), std::string::npos);
    expect_renders_offline(page, dir / "page.png");
    expect_figure_series(page, "compare-history", 4, dir);  // one series per frequency
    if (!HasFailure()) fs::remove_all(dir);
}

TEST(html_report, a_run_that_did_not_complete_gets_a_page_marked_partial_with_the_reason) {
    const fs::path dir = fresh_dir();
    const run_info run = triaxcal::report_testing::certificate_run(dir / "run");
    const calibration_result partial = triaxcal::report_testing::certificate_result(2, false);
    run_end end;
    end.status = "aborted";
    end.reason = "interrupted by the operator (SIGINT) at step 14 of 40";
    end.partial = &partial;
    make_html({{"records", "none"}})->on_run_end(run, end);
    const fs::path page = dir / "run" / "report.html";
    ASSERT_TRUE(fs::exists(page));
    std::string html = html_test::read(page);
    expect_self_contained(html);
    EXPECT_NE(html.find("<title>PARTIAL calibration report"), std::string::npos);
    EXPECT_NE(html.find("PARTIAL REPORT — the run did not complete (aborted): interrupted by the "
                        "operator (SIGINT) at step 14 of 40."),
              std::string::npos);
    EXPECT_NE(html.find("no certificate is issued"), std::string::npos);
    EXPECT_NE(html.find("id=\"run1-main\""), std::string::npos);  // what could be analysed is shown
    expect_renders_offline(page, dir / "page.png", 900);

    // Nothing analysed: the page says so, and shows no result table.
    end.status = "failed";
    end.reason = "daq: timeout";
    end.partial = nullptr;
    make_html()->on_run_end(run, end);
    html = html_test::read(page);
    EXPECT_NE(html.find("(failed): daq: timeout."), std::string::npos);
    EXPECT_NE(html.find("Nothing could be analysed"), std::string::npos);
    EXPECT_EQ(html.find("Main sensitivities"), std::string::npos);

    // A completed run's on_run_end leaves the report of on_result alone.
    const auto before = fs::last_write_time(page);
    end.status = "completed";
    make_html()->on_run_end(run, end);
    EXPECT_EQ(fs::last_write_time(page), before);
    if (!HasFailure()) fs::remove_all(dir);  // a failed test leaves its files to look at
}

TEST(html_report, a_record_the_setting_names_that_the_set_does_not_have_is_refused) {
    const fs::path dir = fresh_dir();
    const run_info run = triaxcal::report_testing::certificate_run(dir / "run");
    const calibration_result r = triaxcal::report_testing::certificate_result(2, false);
    triaxcal::report_testing::certificate_record_set(run.output_dir, r);
    try {
        make_html({{"records", "records/none.csv"}})->on_result(run, r);
        FAIL() << "accepted";
    } catch (const error& e) {
        EXPECT_NE(std::string(e.what()).find("report.html: cannot write: html: records: the record "
                                             "set names no record \"records/none.csv\""),
                  std::string::npos)
            << e.what();
    }
    EXPECT_FALSE(fs::exists(dir / "run" / "report.html"));
    if (!HasFailure()) fs::remove_all(dir);  // a failed test leaves its files to look at
}

// A real run: the shipped Method 3 procedure on the simulated bench with the html report; the
// page states the run's results.json values as rounded, plots one record per frequency end, and
// renders offline.
TEST(html_report, a_method3_run_writes_a_page_of_its_results) {
    const fs::path dir = fresh_dir();
    std::string procedure = html_test::read(source_dir / "procedures/method3-matrix.yaml");
    const std::string examples = "../examples/";
    for (std::size_t at; (at = procedure.find(examples)) != std::string::npos;)
        procedure.replace(at, examples.size(), (source_dir / "examples").string() + "/");
    const std::size_t reports = procedure.find("\nreports:");
    ASSERT_NE(reports, std::string::npos);
    procedure.replace(reports + 1, procedure.find('\n', reports + 1) - reports - 1,
                      "reports: [json, html]");
    std::ofstream(dir / "procedure.yaml") << procedure;
    const fs::path out = dir / "out";
    const std::string cmd = std::string("'") + TRIAXCAL_EXE + "' run '" +
                            (dir / "procedure.yaml").string() + "' --yes --quiet --out '" +
                            out.string() + "' > '" + (dir / "log.txt").string() + "' 2>&1";
    const int raw = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(raw) && (WEXITSTATUS(raw) == 0 || WEXITSTATUS(raw) == 1))
        << html_test::read(dir / "log.txt");
    const fs::path page = out / "report.html";
    ASSERT_TRUE(fs::exists(page)) << html_test::read(dir / "log.txt");
    const std::string html = html_test::read(page);
    expect_self_contained(html);
    const results_document results = read_results_file(out / "results.json");
    for (const auto& p : results.result.points)
        for (int i = 0; i < 3; ++i) {
            ASSERT_TRUE(p.uncertainty && p.uncertainty->main[i]);
            const double s = *p.sensitivity[i][i];
            const auto g = report_support::round_gum(
                s, p.uncertainty->main[i]->expanded_relative * std::fabs(s));
            EXPECT_NE(html.find("<td class=\"num\">" + g.value + "</td><td class=\"num\">" +
                                g.uncertainty + "</td>"),
                      std::string::npos)
                << p.frequency_hz << " Hz, axis " << i;
        }
    EXPECT_NE(html.find("id=\"run1-record1\""), std::string::npos);
    EXPECT_NE(html.find("id=\"run1-record2\""), std::string::npos);
    expect_renders_offline(page, dir / "page.png");
    expect_figure_series(page, "run1-response", 3, dir);
    if (!HasFailure()) fs::remove_all(dir);  // a failed test leaves its files to look at
}
