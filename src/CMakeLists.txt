# The platform-free core: camera, mesh, mappings, images, cube-map layouts, limits, parsing,
# options. It takes bytes and names and touches no file (tests/core checks its undefined symbols).
add_library(envmap_core STATIC
  core/camera.cpp
  core/compare.cpp
  core/mistakes.cpp
  core/mistake_texts.cpp
  core/cubemap.cpp
  core/decimal.cpp
  core/draw.cpp
  core/environment.cpp
  core/lighting.cpp
  core/face_files.cpp
  core/frame.cpp
  core/hdr.cpp
  core/image.cpp
  core/image_codec.cpp
  core/json.cpp
  core/limits.cpp
  core/options.cpp
  core/options_help.cpp
  core/parse.cpp
  core/png_writer.cpp
  core/sphere.cpp
  core/stb_image.cpp
  core/viewer.cpp
)
target_include_directories(envmap_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(envmap_core PUBLIC glm::glm PRIVATE envmap_stb envmap_warnings)
# Third-party code: stb_image 2.27 shifts by negative amounts on some corrupt JPEGs (why: the file).
set_source_files_properties(core/stb_image.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=shift-exponent)

# The renderer: draws a Frame with GL and owns its GL objects.
add_library(envmap_gl STATIC gl/gl.cpp gl/program.cpp gl/renderer.cpp)
target_link_libraries(envmap_gl PUBLIC envmap_core PRIVATE envmap_warnings)

if(EMSCRIPTEN)
  add_subdirectory(web)
  return()
endif()

# Files and folders on disk for the native programs, tools and tests (no GL).
add_library(envmap_files STATIC native/files.cpp)
target_link_libraries(envmap_files PUBLIC envmap_core PRIVATE envmap_warnings)

# What the native programs read: the shaders and textures under their data folder (assets.hpp).
add_library(envmap_native STATIC native/assets.cpp)
target_link_libraries(envmap_native PUBLIC envmap_files envmap_gl PRIVATE envmap_warnings)

# Headless: OSMesa and EGL surfaceless contexts, and the envmap-render command.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
add_library(envmap_headless STATIC headless/context.cpp)
target_link_libraries(envmap_headless PUBLIC envmap_gl PRIVATE PkgConfig::OSMESA PkgConfig::EGL envmap_warnings)

add_executable(envmap-render headless/main.cpp)
target_link_libraries(envmap-render PRIVATE envmap_headless envmap_native envmap_warnings)

add_subdirectory(desktop)

# The programs and their data sit in the build tree as they do once installed: bin/ and
# share/envmap/{shaders,textures}, so that they find their data the same way (assets.cpp).
set_target_properties(envmap-render envmap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(data_files)
file(GLOB_RECURSE data_sources CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag
  ${PROJECT_SOURCE_DIR}/textures/*.png ${PROJECT_SOURCE_DIR}/textures/*.jpg ${PROJECT_SOURCE_DIR}/textures/*.hdr
  ${PROJECT_SOURCE_DIR}/textures/*.txt)
foreach(file ${data_sources})
  set(built ${PROJECT_BINARY_DIR}/share/envmap/${file})
  add_custom_command(OUTPUT ${built}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${PROJECT_SOURCE_DIR}/${file} ${built}
    DEPENDS ${PROJECT_SOURCE_DIR}/${file} VERBATIM)
  list(APPEND data_files ${built})
  get_filename_component(folder ${file} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/${file} DESTINATION share/envmap/${folder})
endforeach()
add_custom_target(envmap_data ALL DEPENDS ${data_files})
add_dependencies(envmap-render envmap_data)
add_dependencies(envmap envmap_data)
install(TARGETS envmap-render envmap RUNTIME DESTINATION bin)
