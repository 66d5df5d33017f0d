cmake_minimum_required(VERSION 3.20)
project(rotconv VERSION 0.1.0 DESCRIPTION "Convert and interpolate 3D rotations" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROTCONV_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(ROTCONV_WERROR "Treat compiler warnings as errors" OFF)
if(ROTCONV_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
# JSON input (src/io/json_framing.cpp, json_plan.cpp, json_walk.cpp): simdjson's On-Demand parser, for its speed (README, tests/bench).
find_package(simdjson REQUIRED)
# YAML input (src/io/yaml_document.cpp): yaml-cpp's event parser, as ros2 topic echo prints
# messages; a YAML parser is far more than a few hundred lines to get right (flow and block
# styles, quoting, multi-line scalars), and Debian has this one.
find_package(yaml-cpp REQUIRED)

# The maths: no I/O, no CLI.
add_library(rotconv_core STATIC
  src/core/result.cpp
  src/core/angles.cpp
  src/core/quaternion.cpp
  src/core/matrix.cpp
  src/core/axis_angle.cpp
  src/core/euler.cpp
  src/core/form.cpp
  src/core/form_table.cpp
  src/core/interpolation.cpp
  src/core/curve.cpp
  src/core/channels.cpp
  src/core/decimal.cpp
  src/core/sampling.cpp
  src/core/frame.cpp
  src/core/rodrigues.cpp
  src/core/algebra.cpp
  src/core/random.cpp
  src/core/identify.cpp
  src/core/pose.cpp
  src/core/translation.cpp
  src/core/reduce.cpp
)
target_include_directories(rotconv_core PUBLIC src)
target_compile_features(rotconv_core PUBLIC cxx_std_20)

# Records in and out.
add_library(rotconv_io STATIC
  src/io/number.cpp
  src/io/tokenizer.cpp
  src/io/input_buffer.cpp
  src/io/reader.cpp
  src/io/record_source.cpp
  src/io/record_layout.cpp
  src/io/text_source.cpp
  src/io/json_source.cpp
  src/io/argument_source.cpp
  src/io/output.cpp
  src/io/writer.cpp
  src/io/json_framing.cpp
  src/io/json_plan.cpp
  src/io/json_walk.cpp
  src/io/ros_stamp.cpp
  src/io/yaml_document.cpp
)
target_link_libraries(rotconv_io PUBLIC rotconv_core PRIVATE fmt::fmt-header-only simdjson::simdjson yaml-cpp)

# Everything but main(), so that tests can link the pipeline too.
add_library(rotconv_cli STATIC
  src/cli/option_groups.cpp
  src/cli/option_table.cpp
  src/cli/generate.cpp
  src/cli/options.cpp
  src/cli/commands.cpp
  src/cli/diagnostics.cpp
  src/cli/records.cpp
  src/cli/record_loops.cpp
  src/cli/runner.cpp
  src/cli/emitter.cpp
  src/cli/convert.cpp
  src/cli/interp.cpp
  src/cli/resample.cpp
  src/cli/sequence.cpp
  src/cli/compose.cpp
  src/cli/inverse.cpp
  src/cli/apply.cpp
  src/cli/diff.cpp
  src/cli/mean.cpp
  src/cli/align.cpp
  src/cli/random.cpp
  src/cli/identify.cpp
  src/cli/pipeline.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(rotconv_cli PUBLIC Threads::Threads)
# fmt header-only: one shared library fewer to load at start-up (and to depend on).
target_link_libraries(rotconv_cli PUBLIC rotconv_io CLI11::CLI11 fmt::fmt-header-only)
target_compile_definitions(rotconv_cli PUBLIC ROTCONV_VERSION="${PROJECT_VERSION}")

add_executable(rotconv src/cli/main.cpp)
target_link_libraries(rotconv PRIVATE rotconv_cli)

foreach(t rotconv_core rotconv_io rotconv_cli rotconv)
  target_compile_options(${t} PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wno-sign-conversion -Wshadow)
  if(ROTCONV_WERROR)
    target_compile_options(${t} PRIVATE -Werror)
  endif()
endforeach()

# Install in the standard places: the binary, the manual, and the three shells' completions.
include(GNUInstallDirs)
install(TARGETS rotconv RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES man/rotconv.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES completions/rotconv.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME rotconv)
install(FILES completions/_rotconv DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)
# Debian's zsh reads /usr/local/share/zsh/site-functions but, under /usr, vendor-completions:
# the file goes there too, so the .deb (prefix /usr) works.
install(FILES completions/_rotconv DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions)
install(FILES completions/rotconv.fish DESTINATION ${CMAKE_INSTALL_DATADIR}/fish/vendor_completions.d)

# A Debian package: cpack -G DEB (dependencies from dpkg-shlibdeps).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rotconv)
set(CPACK_PACKAGE_CONTACT "rotconv developers <dev@rotconv.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "convert and interpolate 3D rotations")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Converts 3D rotations between quaternions, the 24 Euler conventions, axis-angle, rotation\n vectors and 3x3 or 4x4 matrices, and interpolates between them (slerp, squad, Bezier,\n a C2 spline), as text, CSV or JSON.")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_STRIP_FILES ON)
include(CPack)

if(CMAKE_PROJECT_NAME STREQUAL PROJECT_NAME)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
  if(ROTCONV_FUZZ)
    add_subdirectory(tests/fuzz)
  endif()
endif()
