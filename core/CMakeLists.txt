# asr_core: the paper's algorithms on Eigen alone.
file(GLOB_RECURSE ASR_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(asr_core STATIC ${ASR_CORE_SOURCES})
target_include_directories(asr_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(asr_core PUBLIC Eigen3::Eigen)
set_target_properties(asr_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Layering guard: core may include only the standard library, Eigen and itself. Any other
# header (Bullet, GL, OpenCV, yaml-cpp, assimp, sqlite, ...) must fail to compile here.
# -nostdinc++ is not enough (system headers live in /usr/include), so core is compiled with a
# sysroot-like include path: the compiler's own directories, Eigen's, and nothing from
# /usr/include beyond libc. See cmake/CoreIncludeGuard.cmake.
include(${PROJECT_SOURCE_DIR}/cmake/CoreIncludeGuard.cmake)
asr_guard_core_includes(asr_core)
