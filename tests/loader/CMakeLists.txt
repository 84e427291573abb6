# The load boundary, tested with deliberately broken plugins. Each case is built into its own
# directory under <build>/tests/loader/plugins/<case>/ — never into <build>/lib/triaxcal/plugins,
# where the real host would find (and refuse) their duplicate and broken manifests.
set(loader_plugin_root ${CMAKE_BINARY_DIR}/tests/loader/plugins)
set(loader_plugins)

# loader_plugin(<case> <name> <kind> <manifest> <source>): one test plugin in case directory <case>.
function(loader_plugin case name kind manifest source)
  set(TRIAXCAL_PLUGIN_OUTPUT_ROOT ${loader_plugin_root}/${case})
  triaxcal_add_plugin(NAME ${name} KIND ${kind} NO_INSTALL
    MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/plugins/${case}/${manifest}
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plugins/${case}/${source})
  set(loader_plugins ${loader_plugins} ${name} PARENT_SCOPE)
endfunction()

# loader_manifest_only(<case> <name>): a plugin folder holding only its plugin.yaml.
function(loader_manifest_only case name)
  configure_file(plugins/${case}/plugin.yaml ${loader_plugin_root}/${case}/${name}/plugin.yaml COPYONLY)
endfunction()

loader_plugin(good loader_good_method method method.yaml method.cpp)
loader_plugin(good loader_good_instrument instrument instrument.yaml instrument.cpp)
loader_plugin(good loader_good_report report report.yaml report.cpp)
loader_plugin(abi_mismatch loader_abi_mismatch method plugin.yaml abi_mismatch.cpp)
loader_plugin(no_descriptor loader_no_descriptor method plugin.yaml no_descriptor.cpp)
loader_plugin(no_factory loader_no_factory method plugin.yaml no_factory.cpp)
loader_plugin(id_mismatch loader_id_mismatch method plugin.yaml id_mismatch.cpp)
loader_plugin(kind_mismatch loader_kind_mismatch method plugin.yaml kind_mismatch.cpp)
loader_plugin(bad_magic loader_bad_magic method plugin.yaml bad_magic.cpp)
loader_plugin(duplicate_id loader_twin_a method a.yaml twin.cpp)
loader_plugin(duplicate_id loader_twin_b method b.yaml twin.cpp)
loader_plugin(throwing_factory loader_throwing_factory instrument plugin.yaml throwing_factory.cpp)
loader_plugin(undefined_symbol loader_undefined_symbol method plugin.yaml undefined_symbol.cpp)
loader_manifest_only(unparsable loader_unparsable)
loader_manifest_only(no_library loader_no_library)
loader_manifest_only(not_elf loader_not_elf)
# Longer than an ELF header (64 bytes), so the loader reads it and refuses its first bytes.
file(WRITE ${loader_plugin_root}/not_elf/loader_not_elf/libtriaxcal_loader_not_elf.so
     "This file is text, not a shared object: the loader must refuse it by its first four bytes.\n")

triaxcal_add_test(loader_test
  SOURCES loader_errors_test.cpp loader_discovery_test.cpp loader_lifetime_test.cpp
  LIBRARIES triaxcal_host)
target_compile_definitions(loader_test PRIVATE LOADER_PLUGIN_ROOT="${loader_plugin_root}")
add_dependencies(loader_test ${loader_plugins})
