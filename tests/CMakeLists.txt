find_package(doctest REQUIRED)
find_package(nlohmann_json REQUIRED)

# Unit and property tests of the maths and of the record layer: one doctest main for all.
add_executable(rotconv_tests
  main.cpp
  core/test_angles.cpp
  core/test_quaternion_matrix.cpp
  core/test_euler.cpp
  core/test_roundtrip.cpp
  core/test_forms.cpp
  core/test_noise.cpp
  core/test_reference.cpp
  core/test_interpolation.cpp
  core/test_channels.cpp
  core/test_decimal.cpp
  core/test_frame.cpp
  core/test_rodrigues.cpp
  core/test_algebra.cpp
  core/test_pose.cpp
  core/test_translation.cpp
  core/test_reduce.cpp
  io/test_number.cpp
  io/test_tokenizer.cpp
  io/test_writer.cpp
  io/test_json_input.cpp
  io/test_yaml.cpp
  io/test_input_buffer.cpp
  io/test_record_source.cpp
  io/test_record_layout.cpp
  cli/test_records.cpp
  cli/test_runner.cpp
  cli/test_identify.cpp
  cli/test_roles.cpp
  cli/test_commands.cpp
  cli/test_resample.cpp
)
target_link_libraries(rotconv_tests PRIVATE rotconv_cli doctest::doctest nlohmann_json::nlohmann_json)
target_include_directories(rotconv_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rotconv_tests PRIVATE ROTCONV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_compile_options(rotconv_tests PRIVATE -Wall -Wextra)

# One ctest entry per doctest test suite, so the summary names what failed.
foreach(suite angles quaternion_matrix euler roundtrip forms noise reference interpolation channels rates decimal frame rodrigues algebra pose translation reduce number tokenizer writer json_input yaml input_buffer record_source record_layout records runner identify roles commands resample)
  add_test(NAME unit/${suite} COMMAND rotconv_tests --test-suite=${suite} --no-version)
endforeach()

# A test build of the program with the reference routes forced (io::force_reference_paths(), from
# reference_paths.cpp's static initializer): the number formatting through std::to_chars alone,
# and convert's line by line route for every line. Named rotconv in its own folder, so that the
# golden cases' commands run it unchanged. Not installed; the rotconv program has no switch for it.
add_executable(rotconv_reference ${PROJECT_SOURCE_DIR}/src/cli/main.cpp cli/reference_paths.cpp)
target_link_libraries(rotconv_reference PRIVATE rotconv_cli)
set_target_properties(rotconv_reference PROPERTIES OUTPUT_NAME rotconv
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/reference)

# Stress cases: large inputs (hundreds of megabytes, millions of lines, memory limits), run by the
# release build alone; a sanitized build runs everything else (.ci/run: --label-exclude stress).
set(stress_cases
  bad_empty_lines_10_million
  bad_line_100mb_many_fields
  bad_line_100mb_token
  convert_threads_same_output
  faults_out_of_memory
  input_leading_blank_lines
  resample_streamed_memory_limit
)

# CLI golden cases: one folder per case (cmd, optional stdin, stdout, stderr, status, notes).
file(GLOB case_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/cli/cases/*)
foreach(dir ${case_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    set(labels cli)
    if(name IN_LIST stress_cases)
      set(labels cli stress)
    endif()
    add_test(NAME cli/${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_case.sh $<TARGET_FILE_DIR:rotconv> ${dir})
    # A hang fails at ctest's timeout: no case asserts how long it takes.
    set_tests_properties(cli/${name} PROPERTIES LABELS "${labels}" TIMEOUT 600)
    # A case whose output holds numbers (its notes say where they come from, on a line that
    # starts "numbers:") runs again with the reference routes: its expected output must not
    # change by a byte. A case without numbers cannot tell the two routes apart.
    set(numbers "")
    if(EXISTS ${dir}/notes)
      file(STRINGS ${dir}/notes numbers REGEX "^numbers:")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${dir}/notes)
    endif()
    if(numbers AND NOT name IN_LIST stress_cases)
      add_test(NAME cli-reference/${name}
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_case.sh ${CMAKE_CURRENT_BINARY_DIR}/reference ${dir})
      set_tests_properties(cli-reference/${name} PROPERTIES LABELS "cli;reference" TIMEOUT 600)
    endif()
  endif()
endforeach()
# Configure again when a case is added (and, above, when a case's notes change).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/cases)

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

# The longest of these start first under ctest -j (a fresh build folder has no timings yet).
set_tests_properties(cli/bad_record_middle cli/empty_values cli/roundtrip_formats PROPERTIES COST 100)
# A sweep of the option parser's answers (hundreds of runs that stop before any record is read):
# not again under the sanitizers, where fuzz_options covers the same parser (.ci/run).
set_tests_properties(cli/empty_values PROPERTIES LABELS sweep)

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
