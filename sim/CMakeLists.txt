# asr_sim: the world and every adapter to a library (one folder per adapter, docs/architecture.md).
file(GLOB_RECURSE ASR_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(asr_sim STATIC ${ASR_SIM_SOURCES})
target_include_directories(asr_sim PUBLIC ${PROJECT_SOURCE_DIR})
# Position-independent: the Python module (python/) links it into a shared object.
set_target_properties(asr_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(asr_sim
  PUBLIC asr_core
  PRIVATE nlohmann_json::nlohmann_json SQLite::SQLite3 PkgConfig::BULLET PkgConfig::OSMesa PkgConfig::CAIRO assimp::assimp yaml-cpp::yaml-cpp
          opencv_core opencv_imgproc PNG::PNG)
# The project's own meshes (robot parts) are found through this compiled-in folder.
# The replay page's template is there too (assets/replay/), three.js beside it in third_party/.
target_compile_definitions(asr_sim PRIVATE ASR_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
                           ASR_THIRD_PARTY_DIR="${PROJECT_SOURCE_DIR}/third_party")
