// The traceability guard through the command line, on both engines (docs/lab-store.md,
// "Traceability guard"): a reference instrument of the simulated bench that is unknown, retired,
// never calibrated or past its due date refuses the run — YAML and Lua — before anything moves
// (no output directory, no step); one due in the future passes; --override runs, and the reason
// is in the results, the calibration row and the pdf and dcc certificates, whose traceability
// statement cites the bench's instruments and their certificates — the same from `report DIR`.
#include <gtest/gtest.h>
#include <soci/soci.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "run_helpers.hpp"
#include "lab/calibrations.hpp"
#include "store/database.hpp"
#include "store_fixture.hpp"

namespace triaxcal::test {
namespace {

namespace fs = std::filesystem;
using it::triaxcal_cli;

std::string command_output(const std::string& command, int* status = nullptr) {
    std::string out;
    FILE* p = popen(command.c_str(), "r");
    char buf[4096];
    while (p && std::fgets(buf, sizeof buf, p)) out += buf;
    const int s = p ? pclose(p) : -1;
    if (status) *status = s;
    return out;
}

std::string read_text(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The text between `from` and the first `to` after it ("" when absent).
std::string section(const std::string& text, const std::string& from, const std::string& to) {
    const auto a = text.find(from);
    if (a == std::string::npos) return "";
    const auto b = text.find(to, a);
    return text.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

/// pdftotext of a certificate, one line per line (no layout), its whitespace folded.
std::string pdf_text(const fs::path& pdf) {
    std::string t = command_output("pdftotext -enc UTF-8 '" + pdf.string() + "' -");
    return std::regex_replace(t, std::regex("\\s+"), " ");
}

class traceability_guard : public store_test {
protected:
    void SetUp() override {
        store_test::SetUp();
        if (IsSkipped()) return;
        setenv("TRIAXCAL_OPERATOR", "Erika Beispiel", 1);
        auto r = triaxcal_cli({"asset", "import", it::source("examples/assets/assets.csv"), "--db", locator});
        ASSERT_EQ(r.code, 0) << r.err;
    }
    void TearDown() override { unsetenv("TRIAXCAL_OPERATOR"); }

    /// The shipped simulated bench with its reference's asset id and certificate date replaced
    /// ("" date: no certificate), its budget and lab file named absolutely.
    std::string bench(const std::string& asset, const std::string& date) {
        std::string s = read_text(it::source("examples/benches/sim.yaml"));
        s = std::regex_replace(s, std::regex("\\.\\./budgets/"), it::source("examples/budgets") + "/");
        s = std::regex_replace(s, std::regex("\\.\\./lab\\.yaml"), it::source("examples/lab.yaml"));
        s = std::regex_replace(s, std::regex("asset: LDV-0001"), "asset: " + asset);
        if (date.empty())
            s = std::regex_replace(
                s, std::regex("    certificate: .*\\n      number: PTB[^\\n]*\\n( {6}[^\\n]*\\n){3}"), "");
        else
            s = std::regex_replace(s, std::regex("date: \"2026-03-02\""), "date: \"" + date + "\"");
        const fs::path f = dir / ("bench-" + asset + "-" + (date.empty() ? "none" : date) + ".yaml");
        std::ofstream(f) << s;
        return f.string();
    }

    /// A short method-3 procedure on `bench_file` with the json, pdf and dcc reports.
    std::string procedure(const std::string& bench_file) {
        const fs::path f = dir / "p.yaml";
        std::ofstream(f) << "format: triaxcal-procedure/1\n"
                            "name: traceability test\n"
                            "method: matrix-lsq\n"
                            "bench: " << bench_file << "\n"
                            "dut: " << it::source("examples/duts/mems-sim.yaml") << "\n"
                            "mountings:\n"
                            "  - {fixture: clamp, theta_deg: 35, alpha_deg: 45}\n"
                            "  - {fixture: clamp, theta_deg: 35, alpha_deg: 135}\n"
                            "  - {fixture: clamp, theta_deg: 35, alpha_deg: 225}\n"
                            "  - {fixture: clamp, theta_deg: 35, alpha_deg: 315}\n"
                            "excitation:\n"
                            "  frequencies_hz: [1, 2]\n"
                            "  amplitude: {acceleration_mps2: 1.0}\n"
                            "  settle_periods: 3\n"
                            "  acquire_periods: 10\n"
                            "reports: [json, pdf, dcc]\n";
        return f.string();
    }

    std::string lua_procedure(const std::string& reports = "\"json\", \"pdf\"") {
        const fs::path f = dir / "p.lua";
        std::ofstream(f) << "procedure{name = \"traceability test\", method = \"matrix-lsq\",\n"
                            "  reports = {" << reports << "}}\n"
                            "for _, alpha in ipairs{45, 135, 225, 315} do\n"
                            "  mount{fixture = \"clamp\", theta_deg = 35, alpha_deg = alpha}\n"
                            "  excite{frequency_hz = 1, acceleration_mps2 = 1, settle_periods = 3}\n"
                            "  acquire{periods = 10}\n"
                            "end\n";
        return f.string();
    }

    /// `run` with the store, refused: exit 2, the message at the bench's asset key, nothing moved.
    void expect_refused(const std::vector<std::string>& run_args, const std::string& bench_file,
                        const std::string& message) {
        const fs::path out = dir / "refused";
        std::vector<std::string> args = run_args;
        for (const std::string& s : {std::string("--yes"), std::string("--quiet"), std::string("--out"),
                                     out.string(), std::string("--db"), locator})
            args.push_back(s);
        const auto r = triaxcal_cli(args);
        EXPECT_EQ(r.code, 2) << r.out << r.err;
        EXPECT_NE(r.err.find(bench_file + ":22:12: roles.reference.asset: " + message), std::string::npos)
            << r.err;
        EXPECT_NE(r.err.find("`triaxcal run --override \"reason\"` runs anyway"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(out)) << "a refused run claimed its output directory";
        EXPECT_EQ(r.out.find("[  1/"), std::string::npos) << "a refused run took a step: " << r.out;
        EXPECT_EQ(r.out.find("output "), std::string::npos) << r.out;
    }

    std::string override_reason_of(long long calibration) {
        auto db = store::database::open(locator);
        std::string reason;
        soci::indicator ind = soci::i_null;
        db->session() << "SELECT override_reason FROM calibrations WHERE id = :id", soci::use(calibration),
            soci::into(reason, ind);
        return ind == soci::i_null ? "<null>" : reason;
    }
};

TEST_P(traceability_guard, unknown_retired_uncalibrated_and_overdue_references_refuse_the_run) {
    std::string b = bench("LDV-0002", "2026-03-02");
    expect_refused({"run", procedure(b)}, b,
                   "LDV-0002 is not an asset of " + store::printable_locator(locator));
    {
        const auto r = triaxcal_cli({"run", procedure(b), "--yes", "--out", (dir / "x").string(), "--db", locator});
        EXPECT_NE(r.err.find("; did you mean LDV-0001?"), std::string::npos) << r.err;
    }
    b = bench("LDV-0001", "");
    expect_refused({"run", procedure(b)}, b,
                   "LDV-0001 has no valid calibration: none in " + store::printable_locator(locator) +
                       ", and the bench file states no certificate for it");
    b = bench("LDV-0001", "2020-01-01");
    expect_refused({"run", procedure(b)}, b,
                   "LDV-0001 is past its due date: due 2021-12-31T00:00:00Z (last calibration "
                   "2020-01-01 + interval of 730 days); last calibrated: certificate "
                   "PTB-1.71-2026-0815 of 2020-01-01 (issued by Physikalisch-Technische "
                   "Bundesanstalt (PTB), stated in the bench file)");
    // The Lua engine refuses the same, after its plan and before anything moves.
    expect_refused({"run", lua_procedure(), "--bench", b, "--dut", it::source("examples/duts/mems-sim.yaml")},
                   b, "LDV-0001 is past its due date: due 2021-12-31T00:00:00Z");
    // validate says so too (exit 2), for a YAML procedure, a Lua one and the bench itself.
    for (const std::vector<std::string>& v :
         {std::vector<std::string>{"validate", procedure(b), "--db", locator},
          std::vector<std::string>{"validate", lua_procedure(), "--bench", b, "--dut",
                                   it::source("examples/duts/mems-sim.yaml"), "--db", locator},
          std::vector<std::string>{"validate", b, "--db", locator}}) {
        const auto r = triaxcal_cli(v);
        EXPECT_EQ(r.code, 2) << v[1] << r.out << r.err;
        EXPECT_NE(r.err.find("roles.reference.asset: LDV-0001 is past its due date"), std::string::npos)
            << v[1] << r.err;
    }
    auto r = triaxcal_cli({"asset", "retire", "LDV-0001", "--reason", "sent back", "--db", locator});
    ASSERT_EQ(r.code, 0) << r.err;
    b = bench("LDV-0001", "2026-03-02");
    expect_refused({"run", procedure(b)}, b, "LDV-0001 was retired on ");
    r = triaxcal_cli({"run", procedure(b), "--yes", "--out", (dir / "x").string(), "--db", locator});
    EXPECT_NE(r.err.find(" (sent back); "), std::string::npos) << r.err;
    // An empty reason is a usage error, before anything else.
    r = triaxcal_cli({"run", procedure(b), "--yes", "--out", (dir / "x").string(), "--db", locator,
                      "--override", "  "});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--override needs a reason"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "x"));
}

TEST_P(traceability_guard, in_calibration_references_pass_and_the_certificates_cite_them) {
    const std::string b = bench("LDV-0001", "2026-03-02");  // due 2028-03-01
    const fs::path run = dir / "run";
    auto r = triaxcal_cli({"run", procedure(b), "--yes", "--quiet", "--out", run.string(), "--db", locator});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    const auto record = it::read_json(run / "inputs" / "traceability.json");
    EXPECT_EQ(record["references"][0]["check"]["status"], "in calibration");
    EXPECT_EQ(record["references"][0]["check"]["due_utc"], "2028-03-01T00:00:00Z");
    EXPECT_EQ(record["references"][1]["asset"], "DAQ-0007");
    EXPECT_EQ(record["override"], nullptr);
    const std::string index = read_text(run / "recordset.yaml");
    EXPECT_NE(index.find("traceability: {file: inputs/traceability.json"), std::string::npos) << index;

    const std::string pdf = pdf_text(run / "certificate.pdf");
    const std::string statement = section(pdf, "Metrological traceability", "Authorisation");
    for (const char* s : {"The measurements are traceable to the SI through the following reference instruments",
                          "as its bench file names them", "Acme Optics Laser Doppler vibrometer (reference)",
                          "asset LDV-0001, serial LDV-5000-0815", "PTB-1.71-2026-0815",
                          "Physikalisch-Technische Bundesanstalt", "traceable to the SI", "2026-03-02",
                          "due 2028-03-01", "asset DAQ-0007, serial DG24-0007", "EVCL-E-2026-1120"})
        EXPECT_NE(statement.find(s), std::string::npos) << s << "\n" << statement;
    EXPECT_EQ(statement.find("INC-0003"), std::string::npos);  // the lab file's list is not used
    EXPECT_EQ(statement.find("OVERRIDDEN"), std::string::npos);

    const std::string dcc = read_text(run / "certificate.dcc.xml");
    const std::string equipment = section(dcc, "<dcc:measuringEquipments>", "</dcc:measuringEquipments>");
    for (const char* s : {"Reference instruments of bench sim-lf-bench",
                          "Calibration certificate PTB-1.71-2026-0815, issued by Physikalisch-Technische "
                          "Bundesanstalt (PTB), of 2026-03-02, traceable to the SI.",
                          "<dcc:value>asset LDV-0001, serial LDV-5000-0815</dcc:value>",
                          "Calibration certificate EVCL-E-2026-1120", "Traceability guard: in calibration."})
        EXPECT_NE(equipment.find(s), std::string::npos) << s << "\n" << equipment;

    // Later, from the run directory alone: the same statement.
    const fs::path later = dir / "later";
    r = triaxcal_cli({"report", run.string(), "--format", "pdf,dcc", "--out", later.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(section(pdf_text(later / "certificate.pdf"), "Metrological traceability", "Authorisation"),
              statement);
    EXPECT_EQ(section(read_text(later / "certificate.dcc.xml"), "<dcc:measuringEquipments>",
                      "</dcc:measuringEquipments>"),
              equipment);
    int status = 0;
    const std::string schema = std::string(TRIAXCAL_DCC_SCHEMA_DIR) + "/dcc.xsd";
    for (const fs::path& f : {run / "certificate.dcc.xml", later / "certificate.dcc.xml"}) {
        const std::string said = command_output("xmllint --noout --nonet --schema '" + schema + "' '" +
                                                    f.string() + "' 2>&1",
                                                &status);
        EXPECT_EQ(status, 0) << said;
    }
}

TEST_P(traceability_guard, an_override_runs_and_is_recorded_with_who_and_why) {
    const std::string b = bench("LDV-0001", "2020-01-01");  // overdue since 2021-12-31
    const fs::path run = dir / "run";
    const std::string why = "the only vibrometer; back-to-back check against REF-7 passed today";
    auto r = triaxcal_cli({"run", procedure(b), "--yes", "--quiet", "--out", run.string(), "--db", locator,
                           "--override", why});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("note: traceability guard overridden by Erika Beispiel at "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("recorded calibration 1 of asset MEMS-SIM-0001"), std::string::npos) << r.out;

    // The results ...
    const auto results = it::read_json(run / "results.json");
    bool noted = false;
    for (const auto& n : results["notes"])
        noted = noted || (n.get<std::string>().find(why) != std::string::npos &&
                          n.get<std::string>().find("LDV-0001 (reference): past its due date") != std::string::npos);
    EXPECT_TRUE(noted) << results["notes"].dump();
    // ... the record set's traceability record ...
    const auto record = it::read_json(run / "inputs" / "traceability.json");
    EXPECT_EQ(record["override"]["reason"], why);
    EXPECT_EQ(record["override"]["operator"], "Erika Beispiel");
    EXPECT_EQ(record["override"]["assets"], nlohmann::json::array({"LDV-0001"}));
    EXPECT_EQ(record["references"][0]["check"]["status"], "overridden");
    // ... the calibration row ...
    const std::string stored = override_reason_of(1);
    EXPECT_EQ(stored.rfind(why + " (traceability guard overridden by Erika Beispiel at ", 0), 0u) << stored;
    EXPECT_NE(stored.find(" for LDV-0001)"), std::string::npos) << stored;
    // ... and both certificates, at the run and later.
    const std::string pdf = pdf_text(run / "certificate.pdf");
    EXPECT_NE(pdf.find("Traceability guard overridden: the run went ahead although the reference "
                       "instrument LDV-0001 was not shown to be in calibration"),
              std::string::npos)
        << pdf;
    EXPECT_NE(pdf.find("Overridden by Erika Beispiel at "), std::string::npos);
    // No claim of traceability to the SI for a run whose guard was overridden.
    EXPECT_EQ(pdf.find("The measurements are traceable to the SI"), std::string::npos);
    EXPECT_NE(pdf.find("(the traceability guard was overridden: see below)"), std::string::npos);
    EXPECT_NE(pdf.find(why), std::string::npos);
    EXPECT_NE(pdf.find("OVERRIDDEN"), std::string::npos);
    const std::string dcc = read_text(run / "certificate.dcc.xml");
    EXPECT_NE(dcc.find("Traceability guard overridden: the run went ahead although LDV-0001 was not"),
              std::string::npos);
    EXPECT_NE(dcc.find(why), std::string::npos);
    EXPECT_NE(dcc.find("Traceability guard: overridden."), std::string::npos);
    const fs::path later = dir / "later";
    r = triaxcal_cli({"report", run.string(), "--format", "pdf,dcc", "--out", later.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(section(pdf_text(later / "certificate.pdf"), "Metrological traceability", "Authorisation"),
              section(pdf, "Metrological traceability", "Authorisation"));
    // A record edited after the run (the override's reason rewritten) is refused by `db record`
    // and by `report`: nothing recorded, no certificate written.
    const fs::path copy = dir / "edited";
    fs::copy(run, copy, fs::copy_options::recursive);
    {
        std::string t = read_text(copy / "inputs" / "traceability.json");
        t = std::regex_replace(t, std::regex("the only vibrometer"), "the only vibrometrr");
        std::ofstream(copy / "inputs" / "traceability.json", std::ios::trunc) << t;
        auto res = it::read_json(copy / "results.json");
        res["run"]["finished_utc"] = "2027-01-01T00:00:00Z";  // other results than the run's
        std::ofstream(copy / "results.json", std::ios::trunc) << res.dump(2);
    }
    r = triaxcal_cli({"db", "record", copy.string(), "--db", locator});
    EXPECT_EQ(r.code, 4);
    EXPECT_NE(r.err.find("traceability.json: changed since the run wrote it"), std::string::npos) << r.err;
    r = triaxcal_cli({"report", copy.string(), "--format", "pdf", "--out", (dir / "edited-report").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("changed since the run wrote it"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "edited-report" / "certificate.pdf"));
    auto db = store::database::open(locator);
    long long n = 0;
    db->session() << "SELECT count(*) FROM calibrations", soci::into(n);
    EXPECT_EQ(n, 1);
}

TEST_P(traceability_guard, a_lua_run_overridden_carries_the_reason_in_its_results) {
    const std::string b = bench("LDV-0001", "2020-01-01");
    const fs::path run = dir / "lua-run";
    const auto r = triaxcal_cli({"run", lua_procedure(), "--bench", b, "--dut",
                                 it::source("examples/duts/mems-sim.yaml"), "--yes", "--quiet", "--out",
                                 run.string(), "--db", locator, "--override", "Lua override"});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    const std::string notes = it::read_json(run / "results.json")["notes"].dump();
    EXPECT_NE(notes.find("Lua override"), std::string::npos) << notes;
    EXPECT_EQ(it::read_json(run / "inputs" / "traceability.json")["override"]["reason"], "Lua override");
    EXPECT_NE(pdf_text(run / "certificate.pdf").find("Lua override"), std::string::npos);
}

// A reference named by asset alone: its last calibration in the store is cited (certificate
// number and date), resolved when the run starts and kept, so `report DIR` says the same after the
// store has changed.
TEST_P(traceability_guard, a_store_calibration_of_the_reference_is_cited_and_kept_with_the_run) {
    // First the vibrometer itself is calibrated on a bench that does not name it (a DUT file
    // whose id is the asset's), and the store issues that calibration a certificate number.
    std::string first = read_text(bench("LDV-0001", ""));
    first = std::regex_replace(first, std::regex("    asset: LDV-0001[^\\n]*\\n"), "");
    std::ofstream(dir / "first-bench.yaml") << first;
    std::string dut = read_text(it::source("examples/duts/mems-sim.yaml"));
    dut = std::regex_replace(dut, std::regex("id: MEMS-SIM-0001"), "id: LDV-0001");
    std::ofstream(dir / "ldv-as-dut.yaml") << dut;
    auto r = triaxcal_cli({"run", procedure((dir / "first-bench.yaml").string()), "--bench", (dir / "first-bench.yaml").string(),
                           "--dut", (dir / "ldv-as-dut.yaml").string(), "--yes", "--quiet", "--out",
                           (dir / "first").string(), "--db", locator});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    ASSERT_NE(r.out.find("recorded calibration 1 of asset LDV-0001"), std::string::npos) << r.out;
    std::string number;
    {
        auto db = store::database::open(locator);
        number = lab::issue_certificate_number(*db, "sim-lf-bench", 1);
    }
    const std::string finished = it::read_json(dir / "first" / "results.json")["run"]["finished_utc"];

    // Then a run on the bench naming LDV-0001 without a certificate of its own.
    const std::string b = bench("LDV-0001", "");
    const fs::path run = dir / "run";
    r = triaxcal_cli({"run", procedure(b), "--yes", "--quiet", "--out", run.string(), "--db", locator});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    const auto ref = it::read_json(run / "inputs" / "traceability.json")["references"][0];
    EXPECT_EQ(ref["certificate"]["number"], number);
    EXPECT_EQ(ref["certificate"]["source"], "lab store");
    EXPECT_EQ(ref["certificate"]["calibration_id"], 1);
    EXPECT_EQ(ref["certificate"]["date"], finished.substr(0, 10));
    EXPECT_EQ(ref["check"]["status"], "in calibration");
    const std::string statement =
        section(pdf_text(run / "certificate.pdf"), "Metrological traceability", "Authorisation");
    EXPECT_NE(statement.find(number), std::string::npos) << statement;
    EXPECT_NE(statement.find("this laboratory (lab store calibration #1, bench"), std::string::npos) << statement;

    // The store moves on (the vibrometer retired); the run's certificates do not.
    ASSERT_EQ(triaxcal_cli({"asset", "retire", "LDV-0001", "--db", locator}).code, 0);
    r = triaxcal_cli({"report", run.string(), "--format", "pdf", "--out", (dir / "later").string()});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(section(pdf_text(dir / "later" / "certificate.pdf"), "Metrological traceability", "Authorisation"),
              statement);
}

INSTANTIATE_TEST_SUITE_P(engines, traceability_guard,
                         testing::Values(engine_param::sqlite, engine_param::postgresql), engine_name);

// Without a store the guard does not run, and says so; the statement still comes from the bench.
TEST(traceability_guard_no_store, references_are_not_checked_and_the_statement_is_the_benchs) {
    const fs::path home = make_temp_dir("trace-nostore");
    // No default store file there (the old value comes back at the end of the test).
    const char* was = std::getenv("XDG_DATA_HOME");
    const std::string old_data_home = was ? was : "";
    struct restore {
        std::string value;
        bool had;
        ~restore() { had ? setenv("XDG_DATA_HOME", value.c_str(), 1) : unsetenv("XDG_DATA_HOME"); }
    } restore_data_home{old_data_home, was != nullptr};
    setenv("XDG_DATA_HOME", (home / "data").c_str(), 1);
    unsetenv("TRIAXCAL_DB");
    const fs::path run = home / "run";
    const fs::path proc = home / "p.yaml";
    std::string text = read_text(it::source("procedures/method3-matrix.yaml"));
    text = std::regex_replace(text, std::regex("\\.\\./examples/"), it::source("examples") + "/");
    text = std::regex_replace(text, std::regex("reports: \\[json, csv\\]"), "reports: [json, pdf]");
    text = std::regex_replace(text, std::regex("frequencies_hz: \\[0.2, 0.5, 1, 2, 6\\]"), "frequencies_hz: [1]");
    std::ofstream(proc) << text;
    const auto r = triaxcal_cli({"run", proc.string(), "--yes", "--quiet", "--out", run.string(),
                                 "--override", "not needed"});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("note: no lab store in use: the reference instruments the bench names by "
                         "asset id are not checked"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("note: --override given, but the traceability guard did not run: nothing "
                         "overridden"),
              std::string::npos);
    EXPECT_FALSE(fs::exists(home / "data" / "triaxcal" / "lab.db"));
    const auto record = it::read_json(run / "inputs" / "traceability.json");
    EXPECT_EQ(record["references"][0]["check"]["status"], "not checked");
    EXPECT_EQ(record["override"], nullptr);
    const std::string pdf = pdf_text(run / "certificate.pdf");
    EXPECT_NE(pdf.find("PTB-1.71-2026-0815"), std::string::npos);
    EXPECT_EQ(it::read_json(run / "results.json")["notes"].dump().find("overridden"), std::string::npos);
}

// A store in use that cannot be read stops the run before anything moves; validate notes it.
TEST(traceability_guard_no_store, a_store_that_is_down_stops_the_run_and_is_a_note_for_validate) {
    const fs::path home = make_temp_dir("trace-down");
    const std::string url = postgres_cluster::unreachable_url();
    const std::string proc = it::source("procedures/method3-matrix.yaml");
    auto r = triaxcal_cli({"run", proc, "--yes", "--quiet", "--out", (home / "run").string(), "--db", url});
    EXPECT_EQ(r.code, 4) << r.out << r.err;
    EXPECT_NE(r.err.find("error: cannot check the bench's reference instruments: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("; nothing moved"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(home / "run"));
    r = triaxcal_cli({"validate", proc, "--db", url});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("note: the lab store could not be read ("), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("): the reference instruments are not checked"), std::string::npos) << r.out;
}

// A Lua procedure whose pdf report has no lab file is refused in plan mode, as a YAML one is.
TEST(lua_report_labs, a_report_that_needs_a_lab_file_is_refused_before_anything_moves) {
    const fs::path home = make_temp_dir("trace-lualab");
    std::string bench = read_text(it::source("examples/benches/sim.yaml"));
    bench = std::regex_replace(bench, std::regex("\\nlab: [^\\n]*"), "");
    bench = std::regex_replace(bench, std::regex("\\.\\./budgets/"), it::source("examples/budgets") + "/");
    std::ofstream(home / "bench.yaml") << bench;
    std::ofstream(home / "p.lua") << "procedure{name = \"no lab\", method = \"matrix-lsq\",\n"
                                     "  reports = {\"json\", \"dcc\"}}\n"
                                     "mount{fixture = \"clamp\", theta_deg = 35, alpha_deg = 45}\n";
    for (const bool run : {false, true}) {
        std::vector<std::string> args{run ? "run" : "validate", (home / "p.lua").string(), "--bench",
                                      (home / "bench.yaml").string(), "--dut",
                                      it::source("examples/duts/mems-sim.yaml")};
        if (run) args.insert(args.end(), {"--yes", "--out", (home / "out").string()});
        const char* cmd = run ? "run" : "validate";
        const auto r = triaxcal_cli(args);
        EXPECT_EQ(r.code, 2) << cmd << r.out << r.err;
        EXPECT_NE(r.err.find((home / "p.lua").string() + ":1: reports: the dcc report needs a lab file: "
                             "give it a `lab` setting, or `lab:` in the bench file"),
                  std::string::npos)
            << cmd << r.err;
        EXPECT_FALSE(fs::exists(home / "out"));
    }
}

}  // namespace
}  // namespace triaxcal::test
