# libFuzzer targets of the readers (docs/reliability.md; scripts/fuzz). Built with clang by the
# "sanitize" preset of CMakePresets.json, which instruments all code for coverage and ASan/UBSan.
foreach(target scenario objects models nbv_problem sqlite)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${target} PRIVATE asr_sim)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
