# The Python module asr_sim (docs/python.md): the C++ extension _asr_sim built with pybind11 and
# the package's Python files, together in build/python/asr_sim/, so that PYTHONPATH=build/python
# (or scripts/python) makes `import asr_sim` work. The interpreter is the one FindPython picks;
# scripts/setup points it at Debian's /usr/bin/python3, whose numpy, pandas and pytest the
# packages install.
set(PYBIND11_FINDPYTHON ON)  # the Python the top level found
find_package(pybind11 2.10 CONFIG)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "The Python module needs pybind11 (Debian: pybind11-dev, which scripts/setup "
                      "installs); configure with -DASR_PYTHON=OFF to build without it")
endif()

set(ASR_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
file(GLOB ASR_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp)
pybind11_add_module(_asr_sim MODULE ${ASR_BINDING_SOURCES})
target_include_directories(_asr_sim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_asr_sim PRIVATE asr_sim nlohmann_json::nlohmann_json)
set_target_properties(_asr_sim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ASR_PYTHON_DIR}/asr_sim)

# The package's Python files, copied beside the extension whenever they change.
file(GLOB ASR_PACKAGE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/asr_sim/*)
set(ASR_PACKAGE_COPIES)
foreach(f ${ASR_PACKAGE_FILES})
  get_filename_component(name ${f} NAME)
  set(copy ${ASR_PYTHON_DIR}/asr_sim/${name})
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${copy}
                     DEPENDS ${f} COMMENT "asr_sim: ${name}")
  list(APPEND ASR_PACKAGE_COPIES ${copy})
endforeach()
add_custom_target(asr_sim_python ALL DEPENDS ${ASR_PACKAGE_COPIES} _asr_sim)

# The interpreter the module was built for, for scripts/python and the pytest suite.
file(WRITE ${ASR_PYTHON_DIR}/interpreter.txt "${Python_EXECUTABLE}\n")
