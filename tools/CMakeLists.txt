# Tools that make the project's default textures (textures/) and check that they are reproducible.
#
#   envmap-make-textures OUTDIR        writes sky/*.jpg, debug/*.png, room/*.jpg + room.txt, normalmap.png and sunsky.hdr under OUTDIR
#   envmap-compare-textures GEN REF    compares two such trees (PNG byte for byte, JPEG within 2 per channel,
#                                      .hdr decoded, within 2/128 of each pixel's brightest channel)
#
# Regenerate the committed textures with:
#   cmake --build <build> --target envmap-make-textures && <build>/tools/envmap-make-textures textures

find_package(Threads REQUIRED)

add_executable(envmap-make-textures
  make_textures.cpp
  textures/cube_face.cpp
  textures/debug_faces.cpp
  textures/noise.cpp
  textures/normal_map.cpp
  textures/room.cpp
  textures/sky.cpp
  textures/sun_sky.cpp)
target_link_libraries(envmap-make-textures PRIVATE envmap_files glm::glm Threads::Threads envmap_warnings)
# The output must not depend on the build type or the machine: always optimise (a Debug build
# would otherwise take ~30 s to regenerate), and never fuse a*b+c into one rounding (FMA), which
# compilers may otherwise do on targets that have it. The encoders are the core's, built like the
# rest of it: PNG encoding is integer arithmetic, JPEGs are compared within 2 per channel, and
# .hdr files by their decoded values, within 2/128 of each pixel's brightest channel (two steps of
# its shared RGBE mantissa).
target_compile_options(envmap-make-textures PRIVATE -O2 -ffp-contract=off)

add_executable(envmap-compare-textures compare_textures.cpp)
target_link_libraries(envmap-compare-textures PRIVATE envmap_files envmap_warnings)

if(BUILD_TESTING)
  # Regenerate everything into the build tree and compare it with the committed textures.
  # tools/../textures, i.e. ${PROJECT_SOURCE_DIR}/textures of the envmap project
  get_filename_component(_envmap_textures "${CMAKE_CURRENT_SOURCE_DIR}/../textures" ABSOLUTE)
  set(_envmap_regen_script "${CMAKE_CURRENT_BINARY_DIR}/textures_reproducible.cmake")
  file(WRITE "${_envmap_regen_script}" [=[
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${GEN}" "${OUT}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "envmap-make-textures failed (${rc})")
endif()
execute_process(COMMAND "${CMP}" "${OUT}" "${REF}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the regenerated textures in ${OUT} differ from the committed ones in ${REF}; "
                      "if the generator was changed on purpose, regenerate textures/ with it")
endif()
]=])
  add_test(NAME textures_reproducible
    COMMAND "${CMAKE_COMMAND}"
      "-DGEN=$<TARGET_FILE:envmap-make-textures>"
      "-DCMP=$<TARGET_FILE:envmap-compare-textures>"
      "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/regen"
      "-DREF=${_envmap_textures}"
      -P "${_envmap_regen_script}")
  set_tests_properties(textures_reproducible PROPERTIES TIMEOUT 300 LABELS "textures")
endif()
