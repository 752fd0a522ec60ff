cmake_minimum_required(VERSION 3.25)
project(envmap VERSION 0.1.0 LANGUAGES C CXX)

# One codebase, three shells: the web page (Emscripten/WebGL2), the desktop window (GLFW) and the
# headless renderer (OSMesa / EGL). The core and the renderer are shared by all three.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Our warnings, for our targets only (envmap_warnings is linked by each of them).
add_library(envmap_warnings INTERFACE)
target_compile_options(envmap_warnings INTERFACE -Wall -Wextra)

if(EMSCRIPTEN)
  include(cmake/EmscriptenDeps.cmake)
else()
  find_package(glm REQUIRED)
  find_package(PkgConfig REQUIRED)
  find_path(STB_INCLUDE_DIR stb/stb_image.h REQUIRED)
  add_library(envmap_stb INTERFACE)
  target_include_directories(envmap_stb SYSTEM INTERFACE ${STB_INCLUDE_DIR})
endif()

add_subdirectory(src)

if(NOT EMSCRIPTEN)
  include(CTest)
  add_subdirectory(tools)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
  add_subdirectory(bench)
endif()
