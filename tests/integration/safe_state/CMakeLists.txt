# Safe state on every exit path: a real triaxcal process interrupted by a signal mid-run, and a
# run whose instrument fails.
triaxcal_add_test(safe_state_test SOURCES safe_state_test.cpp LIBRARIES triaxcal_host)
target_compile_definitions(safe_state_test PRIVATE TRIAXCAL_EXE="$<TARGET_FILE:triaxcal>")
add_dependencies(safe_state_test triaxcal_runtime)  # runs procedures: host and plugins
