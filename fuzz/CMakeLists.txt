# libFuzzer targets (clang, -DTRIAXCAL_BUILD_FUZZERS=ON)
