# fuzz/: libFuzzer targets, built by the sanitizer preset (`asan`, clang; SWARMBENCH_FUZZ).
add_executable(spec_fuzzer spec_fuzzer.cpp)
target_link_libraries(spec_fuzzer PRIVATE swarmbench_experiments swarmbench_options)
target_link_options(spec_fuzzer PRIVATE -fsanitize=fuzzer)
