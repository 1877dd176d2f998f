find_package(GTest REQUIRED)
include(GoogleTest)

# Every .cpp below tests/<area>/ (tests mirror core/, sim/, app/ and scenarios/; regression/ holds
# the view-count golden table; helpers sit beside them) goes into one test program per area, so
# there is no list to maintain.
set(ASR_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# Test support beside the product: step records of a made-up search for the step pictures'
# tests and the render benchmark (tests/support/sample_steps.h).
add_library(asr_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/sample_steps.cpp)
target_include_directories(asr_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(asr_test_support PUBLIC asr_sim)

foreach(area core sim app scenarios regression)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/layering/")
  if(NOT sources)
    continue()
  endif()
  add_executable(${area}_tests ${sources})
  target_include_directories(${area}_tests PRIVATE ${PROJECT_SOURCE_DIR})
  if(area STREQUAL "core")
    target_link_libraries(${area}_tests PRIVATE asr_core GTest::gtest_main)
  else()
    # sqlite3: tests write the small recordings they read (tests/sim/recording)
    target_link_libraries(${area}_tests PRIVATE asr_sim asr_test_support GTest::gtest_main
                          PNG::PNG yaml-cpp::yaml-cpp nlohmann_json::nlohmann_json SQLite::SQLite3)
  endif()
  target_compile_definitions(${area}_tests PRIVATE
      ASR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      ASR_TEST_DATA_DIR="${ASR_TEST_DATA_DIR}"
      ASR_BINARY_DIR="${PROJECT_BINARY_DIR}"
      ASR_CLI_PATH="$<TARGET_FILE:asr>")
  # Labelled by area, so that `ctest -L core` (and scripts/test --sanitize -L ...) picks programs.
  gtest_discover_tests(${area}_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 120
                       PROPERTIES LABELS ${area})
endforeach()
if(TARGET app_tests)
  add_dependencies(app_tests asr)
endif()

add_subdirectory(core/layering)

# The replay page of real runs in headless Chromium (tests/app/replay_browser_test.py,
# docs/rendering.md "Replay"): Debian's chromium and Python with PIL, both from scripts/setup.
# The module's interpreter, else Debian's (another python3 first on PATH, e.g. pyenv's, may lack
# PIL), as scripts/setup picks it.
if(Python_EXECUTABLE)
  set(ASR_BROWSER_TEST_PYTHON ${Python_EXECUTABLE})
elseif(EXISTS /usr/bin/python3)
  set(ASR_BROWSER_TEST_PYTHON /usr/bin/python3)
else()
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter)
  set(ASR_BROWSER_TEST_PYTHON ${Python_EXECUTABLE})
endif()
add_test(NAME app.ReplayPageInChromium
         COMMAND ${ASR_BROWSER_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/app/replay_browser_test.py
                 --asr $<TARGET_FILE:asr>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(app.ReplayPageInChromium PROPERTIES LABELS "app;browser" TIMEOUT 120)

# The Python module's pytest suite (tests/python/, docs/python.md), one CTest test per file so
# that files run in parallel, with the package built into build/python and the asr CLI beside.
if(ASR_PYTHON)
  file(GLOB ASR_PYTEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(f ${ASR_PYTEST_FILES})
    get_filename_component(name ${f} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${f}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${name} PROPERTIES LABELS python
        ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ASR_CLI=$<TARGET_FILE:asr>")
  endforeach()
endif()

if(ASR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
