# The loader fuzz target (built with -DC2F_FUZZ=ON and clang; see scripts/fuzz-loader.sh) and a
# test replaying its seed corpus in every build.
add_library(c2f_loader_fuzz_entry STATIC loader_fuzz_entry.cpp)
target_link_libraries(c2f_loader_fuzz_entry PUBLIC c2f_bt PRIVATE c2f_warnings)

add_executable(fuzz_corpus_test corpus_replay_test.cpp)
target_compile_definitions(fuzz_corpus_test PRIVATE C2F_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
target_link_libraries(fuzz_corpus_test PRIVATE c2f_loader_fuzz_entry GTest::gtest_main c2f_warnings)
gtest_discover_tests(fuzz_corpus_test)

if(C2F_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "C2F_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++)")
  endif()
  add_executable(loader_fuzzer loader_fuzzer.cpp)
  target_link_libraries(loader_fuzzer PRIVATE c2f_loader_fuzz_entry c2f_warnings)
  target_link_options(loader_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
