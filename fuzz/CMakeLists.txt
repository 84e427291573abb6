# libFuzzer targets (clang, -DTRIAXCAL_BUILD_FUZZERS=ON): one executable per fuzz_*.cpp, linked
# to triaxcal_host, run by tools/fuzz.sh from the seeds in corpus/<name>/.
#
# This directory is added only in a build configured for fuzzing. There the host and SDK
# libraries are instrumented as well (coverage for libFuzzer to steer by, ASan and UBSan to
# catch what the loaders do wrong), and everything linking them gets the sanitizer runtimes.
# Normal builds never see these flags.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TRIAXCAL_BUILD_FUZZERS needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(triaxcal_sanitizers address,undefined)
# No vptr check: it needs the typeinfo of every polymorphic class an instrumented object uses,
# and Debian's SOCI (the lab store) does not export its internal statement classes' typeinfo.
set(triaxcal_sanitize_options -fno-sanitize-recover=undefined -fno-sanitize=vptr -fno-omit-frame-pointer)
# The report plugins' lab-file loader and record reader are parsers of files too (fuzz_lab_file,
# fuzz_record_plot), in their shared support library.
foreach(lib triaxcal_sdk triaxcal_yaml_check triaxcal_host triaxcal_report_support)
  target_compile_options(${lib} PRIVATE
    -fsanitize=fuzzer-no-link,${triaxcal_sanitizers} ${triaxcal_sanitize_options})
  target_link_options(${lib} INTERFACE -fsanitize=${triaxcal_sanitizers})
endforeach()

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${fuzz_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE
    -fsanitize=fuzzer,${triaxcal_sanitizers} ${triaxcal_sanitize_options})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${triaxcal_sanitizers})
  target_link_libraries(${name} PRIVATE triaxcal_host)
  if(name MATCHES "^fuzz_(lab_file|record_plot|traceability_record)$")
    target_link_libraries(${name} PRIVATE triaxcal_report_support)
  endif()
  # Fuzzers read the source tree's inputs (plugin manifests, example bench) in place.
  target_compile_definitions(${name} PRIVATE TRIAXCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
