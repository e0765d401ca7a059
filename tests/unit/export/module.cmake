# The clip tests check the written BVH files with assimp as an outside reader (Debian's
# libassimp-dev; BSD-3-Clause). Linked into this test target only, never into the library or the
# CLI. Without it the check skips with a message.
find_package(assimp QUIET CONFIG)
if(TARGET assimp::assimp)
  target_link_libraries(${target} PRIVATE assimp::assimp)
  target_compile_definitions(${target} PRIVATE DANCECUT_HAVE_ASSIMP=1)
else()
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(DANCECUT_ASSIMP QUIET IMPORTED_TARGET assimp)
  endif()
  if(DANCECUT_ASSIMP_FOUND)
    target_link_libraries(${target} PRIVATE PkgConfig::DANCECUT_ASSIMP)
    target_compile_definitions(${target} PRIVATE DANCECUT_HAVE_ASSIMP=1)
  else()
    message(STATUS "assimp not found: the clip export's outside check (clips_assimp) will skip")
  endif()
endif()
