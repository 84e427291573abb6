# An out-of-tree triaxcal method plugin: built against an installed triaxcal, nothing else.
#
#   cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=<triaxcal prefix>
#   cmake --build build
#   TRIAXCAL_PLUGIN_PATH=$PWD/build/lib/triaxcal/plugins triaxcal plugins
cmake_minimum_required(VERSION 3.25)
project(triaxcal_single_axis_ratio VERSION 1.0.0 LANGUAGES CXX)

find_package(triaxcal REQUIRED)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wpedantic)
endif()

# Builds libtriaxcal_single_axis_ratio.so with hidden visibility and puts it beside a copy of
# plugin.yaml in build/lib/triaxcal/plugins/single-axis-ratio/ (the layout the host searches);
# `cmake --install` puts both under <prefix>/lib/triaxcal/plugins/single-axis-ratio/.
triaxcal_add_plugin(NAME single-axis-ratio KIND method MANIFEST plugin.yaml
  SOURCES single_axis_ratio.cpp)
