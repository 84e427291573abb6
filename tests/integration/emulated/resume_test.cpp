// Issue #5: after a persistent fault (an interlock trip mid-sweep) the run stops safely with its
// records; `triaxcal run --resume OUTDIR` against the repaired bench finishes the remaining
// points over the protocols, and the result agrees with an uninterrupted run within its
// uncertainty (E_n ≤ 1 by `triaxcal compare`).
#include <gtest/gtest.h>

#include "run_support.hpp"

namespace triaxcal::emulated {
namespace {

TEST(EmulatedBench, ResumeAfterAnInterlockTripFinishesTheRun) {
    const emulated_run broken = run_method3({"--trip", "interlock", "--trip-after-starts", "3"});
    ASSERT_EQ(broken.host.code, 4) << broken.host.err;
    ASSERT_EQ(records_on_disk(broken.out), 2);
    const std::string kept = read_text(broken.out / "records" / "0001-m1-f0.2-r1-ref.csv");

    // The interlock is closed again: a fresh emulator without the fault.
    {
        emulator e({});
        const fs::path dir = fresh_dir("resume");
        const finished resumed = run_program({program("triaxcal"), "run", "--resume", broken.out.string(),
                                              "--bench", e.bench_file(dir).string(), "--yes", "--quiet"},
                                             120);
        e.stop();
        ASSERT_EQ(resumed.code, 0) << resumed.out << resumed.err;
    }
    EXPECT_EQ(records_on_disk(broken.out), 20);
    EXPECT_EQ(read_text(broken.out / "records" / "0001-m1-f0.2-r1-ref.csv"), kept);
    EXPECT_NE(read_text(broken.out / "journal.log").find("resume: 2 record(s) kept"), std::string::npos);

    const emulated_run full = run_method3({});
    ASSERT_EQ(full.host.code, 0) << full.host.err;
    const finished cmp = run_program({program("triaxcal"), "compare", (broken.out / "results.json").string(),
                                      (full.out / "results.json").string()},
                                     60);
    EXPECT_EQ(cmp.code, 0) << cmp.out << cmp.err;
}

}  // namespace
}  // namespace triaxcal::emulated
