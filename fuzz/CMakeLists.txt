# libFuzzer harnesses (clang): one program per reader. `scripts/fuzz.sh` runs each for a while
# from its seed corpus (fuzz/corpus/<target>, plus the examples' and the tests' data files).
foreach(target fuzz_mission fuzz_rasp_eng fuzz_csv)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ascent ascent_warnings)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The kept cases (fuzz/corpus/<target>) run once each in the test suite of this build.
if(ASCENT_BUILD_TESTS)
  foreach(target mission rasp_eng csv)
    add_test(NAME fuzz_${target}_corpus
             COMMAND fuzz_${target} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  endforeach()
endif()
