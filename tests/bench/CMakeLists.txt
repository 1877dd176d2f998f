find_package(benchmark REQUIRED)
# One program per *_bench.cpp, written to build/tests/bench/<name>; scripts/bench runs them all.
file(GLOB ASR_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS ASR_BENCH_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE asr_sim asr_test_support benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE ASR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             ASR_TEST_DATA_DIR="${ASR_TEST_DATA_DIR}"
                             ASR_CLI_PATH="$<TARGET_FILE:asr>")
endforeach()
# evaluation_bench times `asr run` processes beside the in-process batch.
add_dependencies(evaluation_bench asr)
