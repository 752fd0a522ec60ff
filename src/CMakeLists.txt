# The platform-free core: camera, mesh, mappings, images, cube-map layouts, parsing, options.
add_library(envmap_core STATIC
  core/camera.cpp
  core/cubemap.cpp
  core/frame.cpp
  core/image.cpp
  core/image_codec.cpp
  core/mapping.cpp
  core/options.cpp
  core/parse.cpp
  core/sphere.cpp
  core/stb_image.cpp)
target_include_directories(envmap_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(envmap_core PUBLIC glm::glm PRIVATE envmap_stb envmap_warnings)
# Third-party code: stb_image 2.27 shifts by negative amounts on some corrupt JPEGs (why: the file).
set_source_files_properties(core/stb_image.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=shift-exponent)
if(NOT EMSCRIPTEN)
  target_sources(envmap_core PRIVATE core/cubemap_folder.cpp core/image_file.cpp)
endif()

# The renderer: draws a Frame with GL and owns its GL objects.
add_library(envmap_gl STATIC gl/gl.cpp gl/program.cpp gl/renderer.cpp)
target_link_libraries(envmap_gl PUBLIC envmap_core PRIVATE envmap_warnings)

if(EMSCRIPTEN)
  add_subdirectory(web)
  return()
endif()

# Shared by the native shells: shaders and textures from the source tree.
add_library(envmap_native STATIC native/assets.cpp)
target_compile_definitions(envmap_native PRIVATE ENVMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(envmap_native PUBLIC envmap_gl PRIVATE envmap_warnings)

# Headless: OSMesa and EGL surfaceless contexts, and the envmap-render command.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
add_library(envmap_headless STATIC headless/context.cpp)
target_link_libraries(envmap_headless PUBLIC envmap_gl PRIVATE PkgConfig::OSMESA PkgConfig::EGL envmap_warnings)

add_executable(envmap-render headless/main.cpp)
target_link_libraries(envmap-render PRIVATE envmap_headless envmap_native envmap_warnings)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/desktop/CMakeLists.txt)
  add_subdirectory(desktop)
endif()
