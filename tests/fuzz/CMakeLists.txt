# The fuzz harnesses (fuzz_harnesses.h): a library the regression test and,
# with TRAINBRIDGE_FUZZ (clang, tools/fuzz), the libFuzzer executable share.
add_library(trainbridge_fuzz_harnesses STATIC fuzz_harnesses.cpp)
target_include_directories(trainbridge_fuzz_harnesses PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(trainbridge_fuzz_harnesses PUBLIC TRAINBRIDGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(trainbridge_fuzz_harnesses PUBLIC trainbridge_cli)

if(TRAINBRIDGE_FUZZ)
  add_executable(fuzz_trainbridge fuzz_main.cpp)
  target_link_libraries(fuzz_trainbridge PRIVATE trainbridge_fuzz_harnesses)
  target_link_options(fuzz_trainbridge PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_trainbridge PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
if(TRAINBRIDGE_TESTS)
  trainbridge_test(fuzz_tests fuzz_regressions_test.cpp)
  target_link_libraries(fuzz_tests PRIVATE trainbridge_fuzz_harnesses)
endif()
