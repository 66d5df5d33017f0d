# Fuzz targets (libFuzzer; build with clang and -DROTCONV_FUZZ=ON, see .ci/run). The libraries
# are then compiled with -fsanitize=fuzzer-no-link plus the sanitizers of CMAKE_CXX_FLAGS.
foreach(target fuzz_reader fuzz_convert fuzz_sequence fuzz_options fuzz_json)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE rotconv_cli)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
