# Tools that make the project's default textures (textures/) and check that they are reproducible.
#
#   envmap-make-textures OUTDIR        writes sky/*.jpg, debug/*.png and normalmap.png under OUTDIR
#   envmap-compare-textures GEN REF    compares two such trees (PNG exactly, JPEG within 2 per channel)
#
# Regenerate the committed textures with:
#   cmake --build <build> --target envmap-make-textures && <build>/tools/envmap-make-textures textures

if(EMSCRIPTEN)
  return()  # host tools only
endif()

find_path(ENVMAP_STB_INCLUDE_DIR
  NAMES stb_image_write.h stb_image.h
  PATHS /usr/include/stb /usr/local/include/stb
  PATH_SUFFIXES stb
  DOC "Folder holding stb_image.h and stb_image_write.h (Debian/Ubuntu: libstb-dev, /usr/include/stb)")
if(NOT ENVMAP_STB_INCLUDE_DIR)
  message(WARNING "stb_image_write.h not found (install libstb-dev or set ENVMAP_STB_INCLUDE_DIR): "
                  "the texture tools are not built")
  return()
endif()

find_package(Threads REQUIRED)

function(envmap_tool_setup target)
  target_compile_features(${target} PRIVATE cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_include_directories(${target} SYSTEM PRIVATE "${ENVMAP_STB_INCLUDE_DIR}")
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  elseif(MSVC)
    target_compile_options(${target} PRIVATE /W4)
  endif()
endfunction()

add_executable(envmap-make-textures make_textures.cpp)
envmap_tool_setup(envmap-make-textures)
target_link_libraries(envmap-make-textures PRIVATE Threads::Threads)
# The output must not depend on the build type or the machine: always optimise (a Debug build
# would otherwise take ~30 s to regenerate), and never fuse a*b+c into one rounding (FMA), which
# compilers may otherwise do on targets that have it.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(envmap-make-textures PRIVATE -O2 -ffp-contract=off)
elseif(MSVC)
  target_compile_options(envmap-make-textures PRIVATE /fp:precise)
endif()

add_executable(envmap-compare-textures compare_textures.cpp)
envmap_tool_setup(envmap-compare-textures)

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
