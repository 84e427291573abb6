// Discovery reads manifests only: listing, finding and suggesting plugins never loads a library.
#include <cstdlib>
#include <sstream>

#include "loader_support.hpp"
#include "registry/listing.hpp"
#include "registry/registry.hpp"

using namespace loader_test;
using triaxcal::registry::plugin_registry;

namespace {

const char* const good_targets[] = {"loader_good_method", "loader_good_instrument",
                                    "loader_good_report"};

}  // namespace

TEST(loader_discovery, listing_needs_no_dlopen) {
    plugin_registry r({case_dir("good"), case_dir("no_library")});
    ASSERT_EQ(r.manifests().size(), 4u);
    for (const char* target : good_targets)
        EXPECT_FALSE(is_loaded(library_of("good", target))) << target;

    ASSERT_NE(r.find("good-method"), nullptr);
    EXPECT_EQ(r.find("good-method")->kind, "method");
    EXPECT_EQ(r.find("good-method")->version, "2.3.4");
    EXPECT_EQ(r.find("good-method", "method"), r.find("good-method"));
    EXPECT_EQ(r.find("good-method", "report"), nullptr);
    EXPECT_EQ(r.find("good-instrument")->roles, std::vector<std::string>{"positioner"});
    EXPECT_EQ(r.find("no-such-plugin"), nullptr);
}

TEST(loader_discovery, plugin_table_lists_id_kind_version_and_path) {
    plugin_registry r({case_dir("good"), case_dir("no_library")});
    std::ostringstream out;
    triaxcal::registry::print_plugin_table(out, r.manifests());
    const std::string good = case_dir("good").string();
    // Sorted by kind then id; columns two blanks wider than their widest cell.
    const std::string expected =
        "id               kind        version  path\n"
        "good-instrument  instrument  1.0.0    " + good + "/loader_good_instrument\n"
        "good-method      method      2.3.4    " + good + "/loader_good_method\n"
        "good-report      report      1.0.0    " + good + "/loader_good_report\n"
        "no-library       report      0.9.0    " + case_dir("no_library").string() +
        "/loader_no_library\n";
    EXPECT_EQ(out.str(), expected);
    for (const char* target : good_targets)
        EXPECT_FALSE(is_loaded(library_of("good", target))) << target;
}

TEST(loader_discovery, suggestions_for_misspelt_ids) {
    plugin_registry r({case_dir("good")});
    EXPECT_EQ(r.suggest("good-metod", "method"), "good-method");
    EXPECT_EQ(r.suggest("good-reprot", "report"), "good-report");
    EXPECT_EQ(r.suggest("good-metod", ""), "good-method");  // any kind
    EXPECT_EQ(r.suggest("matrix-lsq", "method"), "");       // nothing close
    EXPECT_EQ(r.suggest("good-method", "instrument"), "");  // close only in another kind
}

TEST(loader_discovery, missing_and_repeated_directories_are_skipped) {
    const fs::path good = case_dir("good");
    // The same directory twice, a subdirectory of it, and a directory that does not exist: each
    // manifest is found once, so no duplicate-id error.
    plugin_registry r({good, good / ".", good / "loader_good_method", good / "no-such-dir"});
    EXPECT_EQ(r.manifests().size(), 3u);
    plugin_registry empty({fs::path(LOADER_PLUGIN_ROOT) / "no-such-dir"});
    EXPECT_TRUE(empty.manifests().empty());
    EXPECT_MENTIONS(plugin_error_of([&] { empty.make_method("good-method"); }),
                    "searched: (no existing plugin directory)");
}

TEST(loader_discovery, default_search_path_is_beside_the_executable_then_the_environment) {
    ASSERT_EQ(setenv("TRIAXCAL_PLUGIN_PATH", "/opt/a:/opt/b::relative/dir", 1), 0);
    const auto path = plugin_registry::default_search_path();
    unsetenv("TRIAXCAL_PLUGIN_PATH");
    ASSERT_EQ(path.size(), 4u);  // the empty entry between "::" is dropped
    // This test runs from <build>/bin, so the first entry is the build tree's plugin folder.
    EXPECT_EQ(fs::weakly_canonical(path[0]),
              fs::weakly_canonical(fs::path(TRIAXCAL_BINARY_DIR) / TRIAXCAL_PLUGIN_SUBDIR));
    EXPECT_EQ(path[1], fs::path("/opt/a"));
    EXPECT_EQ(path[2], fs::path("/opt/b"));
    EXPECT_EQ(path[3], fs::path("relative/dir"));
    EXPECT_EQ(plugin_registry::default_search_path().size(), 1u);  // unset: only the first
}
