#pragma once
// Helpers shared by the loader tests: where each case's plugins were built, whether a library is
// in the process right now, and the message of the plugin_error an action throws.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "triaxcal/error.hpp"

namespace loader_test {

namespace fs = std::filesystem;

/// <build>/tests/loader/plugins/<name>: one directory per case, as tests/loader/CMakeLists.txt
/// builds them (canonical, as the registry reports paths).
inline fs::path case_dir(const std::string& name) {
    return fs::canonical(fs::path(LOADER_PLUGIN_ROOT) / name);
}

/// The library of plugin target `target` in case `name`.
inline fs::path library_of(const std::string& name, const std::string& target) {
    return case_dir(name) / target / ("libtriaxcal_" + target + ".so");
}

/// True if `library` is loaded in this process (dlopen with RTLD_NOLOAD never loads it).
inline bool is_loaded(const fs::path& library) {
    void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_NOLOAD);
    if (!handle) return false;
    dlclose(handle);  // drop the reference RTLD_NOLOAD just took
    return true;
}

/// The message of the plugin_error `action` throws; fails the test if it throws nothing or
/// something else.
template <class Action>
std::string plugin_error_of(Action&& action) {
    try {
        action();
    } catch (const triaxcal::plugin_error& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected a plugin_error, got: " << e.what();
        return {};
    }
    ADD_FAILURE() << "expected a plugin_error, nothing was thrown";
    return {};
}

}  // namespace loader_test

/// EXPECT that `message` contains `part`, printing both otherwise.
#define EXPECT_MENTIONS(message, part) \
    EXPECT_NE(std::string(message).find(part), std::string::npos) << "in: " << (message)
