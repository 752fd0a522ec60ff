# Header-only dependencies for the Emscripten (web) build, and the Debian emscripten quirks.
#
# - No -I/usr/include: it would drag the host's libc headers into a wasm build. GLM and stb reach
#   emcc through a build-local folder of symlinks instead (<build>/web-include/glm, .../stb).
# - Debian's emcc needs NODE_PATH=/usr/share/nodejs to find acorn. The presets set it for the
#   configure step; the launchers below set it for every compile and link, whoever runs the build.

set(ENVMAP_SYSTEM_INCLUDE_DIR "/usr/include" CACHE PATH "Where the host's glm/ and stb/ headers are")
set(ENVMAP_NODE_PATH "/usr/share/nodejs" CACHE PATH "Debian's Node.js module folder (acorn for emcc)")

set(ENV{NODE_PATH} "${ENVMAP_NODE_PATH}")
set(envmap_emcc_launcher ${CMAKE_COMMAND} -E env NODE_PATH=${ENVMAP_NODE_PATH})
set(CMAKE_C_COMPILER_LAUNCHER ${envmap_emcc_launcher})
set(CMAKE_CXX_COMPILER_LAUNCHER ${envmap_emcc_launcher})
set(CMAKE_C_LINKER_LAUNCHER ${envmap_emcc_launcher})
set(CMAKE_CXX_LINKER_LAUNCHER ${envmap_emcc_launcher})

set(envmap_web_include "${CMAKE_BINARY_DIR}/web-include")
file(MAKE_DIRECTORY "${envmap_web_include}")
foreach(dependency glm stb)
  set(header_dir "${ENVMAP_SYSTEM_INCLUDE_DIR}/${dependency}")
  if(NOT IS_DIRECTORY "${header_dir}")
    message(FATAL_ERROR "${header_dir} is missing: install libglm-dev and libstb-dev (scripts/setup)")
  endif()
  file(CREATE_LINK "${header_dir}" "${envmap_web_include}/${dependency}" SYMBOLIC)
endforeach()

add_library(envmap_web_glm INTERFACE)
target_include_directories(envmap_web_glm SYSTEM INTERFACE "${envmap_web_include}")
add_library(glm::glm ALIAS envmap_web_glm)

add_library(envmap_stb INTERFACE)
target_include_directories(envmap_stb SYSTEM INTERFACE "${envmap_web_include}")

# The smallest code: -Oz rather than CMake's -Os for the web's MinSizeRel (the preset's type).
set(CMAKE_C_FLAGS_MINSIZEREL "-Oz -DNDEBUG")
set(CMAKE_CXX_FLAGS_MINSIZEREL "-Oz -DNDEBUG")
# No exceptions and no RTTI anywhere in the web build (the core reports errors through Result), and
# link-time optimisation across the core, the renderer and the shell: a smaller wasm.
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions> $<$<COMPILE_LANGUAGE:CXX>:-fno-rtti> -flto)
add_link_options(-flto)
