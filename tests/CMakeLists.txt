find_package(doctest REQUIRED)
find_package(nlohmann_json REQUIRED)

# Unit and property tests of the maths and of the record layer: one doctest main for all.
add_executable(rotconv_tests
  main.cpp
  core/test_angles.cpp
  core/test_quaternion_matrix.cpp
  core/test_euler.cpp
  core/test_roundtrip.cpp
  core/test_reference.cpp
  core/test_interpolation.cpp
  core/test_channels.cpp
  core/test_decimal.cpp
  core/test_frame.cpp
  core/test_rodrigues.cpp
  core/test_algebra.cpp
  io/test_number.cpp
  io/test_tokenizer.cpp
  io/test_writer.cpp
  io/test_json_input.cpp
  io/test_input_buffer.cpp
  io/test_record_source.cpp
  cli/test_records.cpp
  cli/test_runner.cpp
  cli/test_identify.cpp
  cli/test_roles.cpp
)
target_link_libraries(rotconv_tests PRIVATE rotconv_cli doctest::doctest nlohmann_json::nlohmann_json)
target_include_directories(rotconv_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rotconv_tests PRIVATE ROTCONV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_compile_options(rotconv_tests PRIVATE -Wall -Wextra)

# One ctest entry per doctest test suite, so the summary names what failed.
foreach(suite angles quaternion_matrix euler roundtrip reference interpolation channels rates decimal frame rodrigues algebra number tokenizer writer json_input input_buffer record_source records runner identify roles)
  add_test(NAME unit/${suite} COMMAND rotconv_tests --test-suite=${suite} --no-version)
endforeach()

# CLI golden cases: one folder per case (cmd, optional stdin, stdout, stderr, status).
file(GLOB case_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/cli/cases/*)
foreach(dir ${case_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    add_test(NAME cli/${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_case.sh $<TARGET_FILE_DIR:rotconv> ${dir})
    # The same case with the fast routes turned off (convert's for lines of plain numbers, and
    # the number formatter's): the expected output must not change by a byte.
    add_test(NAME cli-reference/${name}
             COMMAND env ROTCONV_REFERENCE=1 bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_case.sh $<TARGET_FILE_DIR:rotconv> ${dir})
  endif()
endforeach()

# Every output format of rotconv read back by rotconv (issue 14): the same rotations.
add_test(NAME cli/roundtrip_formats
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/roundtrip_formats.sh $<TARGET_FILE_DIR:rotconv>)

# A bad record in the middle of every input format, for every command that reads records:
# fail-fast and --keep-going write what the good records give; -j N writes what -j 1 does (issue 20).
add_test(NAME cli/bad_record_middle
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_record_middle.sh $<TARGET_FILE_DIR:rotconv>)

# Every value option of every command refuses an empty value (issue 20): enumerated from --help.
add_test(NAME cli/empty_values
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/empty_values.sh $<TARGET_FILE:rotconv> ${CMAKE_SOURCE_DIR})

# Benchmark tools (tests/bench/run.sh): the floor program, the input generator, and the
# micro-benchmark of number parsing and formatting (tests/bench/README.md).
add_executable(rotconv_bench_floor bench/floor.cpp)
target_compile_features(rotconv_bench_floor PRIVATE cxx_std_20)
add_executable(rotconv_bench_generate bench/generate.cpp)
target_link_libraries(rotconv_bench_generate PRIVATE rotconv_core)
add_executable(rotconv_bench_numbers bench/numbers.cpp)
target_link_libraries(rotconv_bench_numbers PRIVATE rotconv_io)
target_compile_options(rotconv_bench_numbers PRIVATE -Wall -Wextra)
add_subdirectory(docs)
