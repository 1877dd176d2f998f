# The `asr` command-line tool, built at build/app/asr.
file(GLOB ASR_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(asr ${ASR_APP_SOURCES})
target_link_libraries(asr PRIVATE asr_sim CLI11::CLI11)
