# Fuzz targets (libFuzzer; build with clang and -DROTCONV_FUZZ=ON, see .ci/run). The libraries
# are then compiled with -fsanitize=fuzzer-no-link plus the sanitizers of CMAKE_CXX_FLAGS.
# fuzz_command checks that JSON output parses: nlohmann_json's parser, as the unit tests use it.
find_package(nlohmann_json REQUIRED)
foreach(target fuzz_reader fuzz_convert fuzz_sequence fuzz_options fuzz_json fuzz_command fuzz_yaml)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE rotconv_cli)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_command PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(fuzz_yaml PRIVATE nlohmann_json::nlohmann_json yaml-cpp)
