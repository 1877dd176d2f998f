cmake_minimum_required(VERSION 3.25)
project(asr_sim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ASR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ASR_BUILD_BENCHMARKS "Build the Google Benchmark programs in tests/bench" ON)

option(ASR_PYTHON "Build the Python module asr_sim into build/python (pybind11; docs/python.md)" ON)
option(ASR_WERROR "Treat compiler warnings as errors (scripts/setup turns it on)" OFF)
option(ASR_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang; the sanitize preset)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(ASR_WERROR)
  add_compile_options(-Werror)
endif()

# Repeated builds (a second clone, a clean rebuild) compile from ccache when it is installed.
# Paths are made relative to the source tree, and the build folder is left out of the hash of
# objects with debug information (the sanitize preset's line tables), so clones in other folders
# share the cache; such an object's debug information may then name another clone's folder.
find_program(ASR_CCACHE ccache)
if(ASR_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      CCACHE_NOHASHDIR=1 ${ASR_CCACHE})
endif()

# Dependencies (see docs/architecture.md and the pitfalls in docs/dependencies.md).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
# Bullet's own CMake config is broken on Debian (relative paths); pkg-config gives absolute ones.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
# OSMesa only: linking libGL/libOpenGL as well makes every gl* call hit the GLVND dispatcher.
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)
# 2-D drawings as PNG, SVG and PDF with real fonts (sim/render/vector_canvas.h).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(assimp 5.2 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)   # 0.7 exports only the plain name
endif()
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
# PNG files through libpng: OpenCV's imgcodecs would load ~120 more shared libraries at start-up.
find_package(PNG 1.6 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)                      # original ASR recordings (sim/io)
find_package(CLI11 2 CONFIG REQUIRED)
if(ASR_PYTHON)
  # The interpreter the module is built for and the pytest suite runs with (python/CMakeLists.txt).
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
endif()

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(app)
if(ASR_PYTHON)
  add_subdirectory(python)
endif()

if(ASR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ASR_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ASR_BUILD_FUZZERS needs clang (libFuzzer): use the sanitize preset")
  endif()
  add_subdirectory(tests/fuzz)
endif()
