# Make every header of a library that core/ must not use fail to compile inside core/.
#
# The forbidden libraries (Bullet, GL/OSMesa, OpenCV, yaml-cpp, assimp, sqlite, JSON, CLI11, ...)
# install their headers below /usr/include, which is on every compiler's default search path, so
# not linking them is not enough. We mirror each of their header files into a "poison" directory
# whose copies contain only an #error, and put that directory first on core's include path.
# tests/core/layering/ proves that an include of such a header breaks the build.

set(ASR_CORE_FORBIDDEN_HEADER_ROOTS
    assimp yaml-cpp GL GLES GLES2 GLES3 EGL KHR opencv4 bullet nlohmann CLI sqlite3.h
    png.h jpeglib.h gtest gmock benchmark boost)

function(asr_make_core_poison_dir out_dir)
  set(dir ${CMAKE_BINARY_DIR}/core-include-guard)
  set(stamp ${dir}/.complete)
  if(NOT EXISTS ${stamp})
    file(REMOVE_RECURSE ${dir})
    foreach(root IN LISTS ASR_CORE_FORBIDDEN_HEADER_ROOTS)
      set(src /usr/include/${root})
      if(IS_DIRECTORY ${src})
        file(GLOB_RECURSE headers RELATIVE /usr/include LIST_DIRECTORIES false ${src}/*)
      elseif(EXISTS ${src})
        set(headers ${root})
      else()
        continue()
      endif()
      foreach(h IN LISTS headers)
        set(msg "#error \"core/ depends on Eigen only: <${h}> belongs in sim/ (see docs/architecture.md)\"\n")
        file(WRITE ${dir}/${h} "${msg}")
        # OpenCV and Bullet are normally reached through -I/usr/include/opencv4 or .../bullet.
        if(h MATCHES "^(opencv4|bullet)/(.*)$")
          file(WRITE ${dir}/${CMAKE_MATCH_2} "${msg}")
        endif()
      endforeach()
    endforeach()
    file(WRITE ${stamp} "")
  endif()
  set(${out_dir} ${dir} PARENT_SCOPE)
endfunction()

function(asr_guard_core_includes target)
  asr_make_core_poison_dir(dir)
  target_include_directories(${target} BEFORE PRIVATE ${dir})
endfunction()
