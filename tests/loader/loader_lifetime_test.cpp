// A good plugin of each kind works across the boundary, and an object keeps its library loaded
// after the registry is gone (DESIGN.md principle 4).
#include <fstream>

#include "loader_support.hpp"
#include "registry/registry.hpp"

using namespace loader_test;
using triaxcal::registry::plugin_registry;

namespace {

/// Three records at 2.5 Hz: the echo method reports that frequency and count back.
triaxcal::record_set three_records() {
    triaxcal::record_set rs;
    rs.records.resize(3);
    for (auto& rec : rs.records) rec.frequency_hz = 2.5;
    return rs;
}

}  // namespace

TEST(loader_lifetime, method_keeps_its_library_loaded_until_destroyed) {
    const fs::path lib = library_of("good", "loader_good_method");
    ASSERT_FALSE(is_loaded(lib));
    std::shared_ptr<triaxcal::method> method;
    {
        plugin_registry r({case_dir("good")});
        method = r.make_method("good-method");
        EXPECT_TRUE(is_loaded(lib));
    }
    EXPECT_TRUE(is_loaded(lib)) << "the registry is gone, the object still needs its code";
    triaxcal::parameter_map params;
    params.set("gain", 4.25);
    const auto points = method->analyze(three_records(), params);  // code inside the library
    ASSERT_EQ(points.size(), 1u);
    EXPECT_EQ(points[0].frequency_hz, 2.5);
    EXPECT_EQ(points[0].records, 3);
    EXPECT_EQ(points[0].sensitivity[0][0], 4.25);
    method.reset();
    EXPECT_FALSE(is_loaded(lib)) << "nothing refers to the library any more";
}

TEST(loader_lifetime, objects_of_one_library_share_it) {
    const fs::path lib = library_of("good", "loader_good_method");
    std::shared_ptr<triaxcal::method> first, second;
    {
        plugin_registry r({case_dir("good")});
        first = r.make_method("good-method");
        second = r.make_method("good-method");
    }
    EXPECT_NE(first.get(), second.get());
    first.reset();
    EXPECT_TRUE(is_loaded(lib)) << "the second object still lives";
    second.reset();
    EXPECT_FALSE(is_loaded(lib));
}

TEST(loader_lifetime, instrument_gets_its_context) {
    plugin_registry r({case_dir("good")});
    triaxcal::instrument_context c;
    c.role = "positioner";
    c.settings.set("serial", std::string("SN-42"));
    c.seed = 7;
    const auto inst = r.make_instrument("good-instrument", c);
    EXPECT_EQ(inst->identity(), "loader-test instrument as positioner, serial SN-42, seed 7");
}

TEST(loader_lifetime, report_writes_from_inside_the_library) {
    const fs::path out = fs::temp_directory_path() / ("triaxcal-loader-" + std::to_string(getpid()));
    fs::create_directories(out);
    {
        plugin_registry r({case_dir("good")});
        triaxcal::parameter_map settings;
        settings.set("file_name", std::string("line.txt"));
        const auto rep = r.make_report("good-report", settings);
        triaxcal::run_info run;
        run.output_dir = out.string();
        triaxcal::calibration_result result;
        result.method = "good-method";
        result.dut_id = "MEMS-X";
        result.points.resize(2);
        rep->on_result(run, result);
    }
    std::ifstream in(out / "line.txt");
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "good-method MEMS-X 2");
    fs::remove_all(out);
}
