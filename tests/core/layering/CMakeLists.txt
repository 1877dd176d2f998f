# Proves the layering guard of core/: a core-like translation unit that includes a library
# header from sim/'s world must fail to compile. Built on demand by CTest, expected to fail.
foreach(probe yaml_cpp assimp osmesa sqlite opencv bullet)
  add_library(core_layering_probe_${probe} OBJECT EXCLUDE_FROM_ALL probe_${probe}.cpp)
  target_link_libraries(core_layering_probe_${probe} PRIVATE Eigen3::Eigen)
  asr_guard_core_includes(core_layering_probe_${probe})
  add_test(NAME CoreLayering.RejectsInclude_${probe}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target core_layering_probe_${probe})
  # Pass only when the build fails for the right reason: the guard's #error message.
  set_tests_properties(CoreLayering.RejectsInclude_${probe} PROPERTIES
      PASS_REGULAR_EXPRESSION "core/ depends on Eigen only" RUN_SERIAL TRUE)
endforeach()

# And a translation unit with Eigen and the standard library alone compiles.
add_library(core_layering_probe_eigen OBJECT EXCLUDE_FROM_ALL probe_eigen.cpp)
target_link_libraries(core_layering_probe_eigen PRIVATE Eigen3::Eigen)
asr_guard_core_includes(core_layering_probe_eigen)
target_include_directories(core_layering_probe_eigen PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME CoreLayering.AcceptsEigenAndStd
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target core_layering_probe_eigen)
set_tests_properties(CoreLayering.AcceptsEigenAndStd PROPERTIES RUN_SERIAL TRUE)

# A strategy cannot reach ground truth (docs/strategies.md): the strategy API alone compiles,
# and naming the constellation or the scenario through it, or making a look from a strategy's
# read-only episode, fails to compile.
add_library(core_layering_probe_strategy_api OBJECT EXCLUDE_FROM_ALL probe_strategy_api.cpp)
target_link_libraries(core_layering_probe_strategy_api PRIVATE Eigen3::Eigen)
target_include_directories(core_layering_probe_strategy_api PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME StrategyApi.Compiles
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR}
                 --target core_layering_probe_strategy_api)
set_tests_properties(StrategyApi.Compiles PROPERTIES RUN_SERIAL TRUE)
foreach(probe constellation scenario acts)
  add_library(core_layering_probe_strategy_${probe} OBJECT EXCLUDE_FROM_ALL
              probe_strategy_${probe}.cpp)
  target_link_libraries(core_layering_probe_strategy_${probe} PRIVATE Eigen3::Eigen)
  target_include_directories(core_layering_probe_strategy_${probe} PRIVATE ${PROJECT_SOURCE_DIR})
endforeach()
# Each passes only when the build fails for the reason it probes (GCC's and clang's wordings).
add_test(NAME StrategyApi.DoesNotDeclareTheConstellation
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR}
                 --target core_layering_probe_strategy_constellation)
set_tests_properties(StrategyApi.DoesNotDeclareTheConstellation PROPERTIES RUN_SERIAL TRUE
    PASS_REGULAR_EXPRESSION "Constellation.*(has not been declared|does not name|no type named|no member named|not a member)")
add_test(NAME StrategyApi.DoesNotDeclareTheScenario
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR}
                 --target core_layering_probe_strategy_scenario)
set_tests_properties(StrategyApi.DoesNotDeclareTheScenario PROPERTIES RUN_SERIAL TRUE
    PASS_REGULAR_EXPRESSION "Scenario.*(has not been declared|does not name|no type named|no member named|not a member)")
add_test(NAME StrategyApi.SeesTheEpisodeReadOnly
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR}
                 --target core_layering_probe_strategy_acts)
set_tests_properties(StrategyApi.SeesTheEpisodeReadOnly PROPERTIES RUN_SERIAL TRUE
    PASS_REGULAR_EXPRESSION "discards qualifiers|'this' argument has type 'const")
