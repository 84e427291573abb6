# Google Benchmark programs, one per bench_<area>.cpp; figures recorded in docs/performance.md.
# Run: build/bin/bench_<area> (build with CMAKE_BUILD_TYPE=Release for figures).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE triaxcal_host benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE TRIAXCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
target_link_libraries(bench_drivers PRIVATE triaxcal_modbus triaxcal_serial)
target_link_libraries(bench_budget PRIVATE triaxcal_matrix_lsq_core)
add_dependencies(bench_steps triaxcal_runtime)  # runs procedures: host and plugins
# bench_reports loads the report plugins and uses the reports' hand-built 20-frequency result.
target_include_directories(bench_reports PRIVATE ${PROJECT_SOURCE_DIR}/plugins/reports/testing)
target_compile_definitions(bench_reports PRIVATE TRIAXCAL_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(bench_reports json csv dcc html pdf)
# bench_due fills its store with SOCI's bulk statements.
target_link_libraries(bench_due PRIVATE SOCI::soci)
