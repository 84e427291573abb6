# Listing plugins and validating a procedure read manifests only: no plugin library is mapped.
# Its own executable, so no other test has loaded a plugin into the process before.
triaxcal_add_test(manifests_only_test SOURCES manifests_only_test.cpp LIBRARIES triaxcal_host)
add_dependencies(manifests_only_test triaxcal_runtime)  # runs procedures: host and plugins
