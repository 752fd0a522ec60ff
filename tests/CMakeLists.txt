# Tests, split by what they need:
#   core/       pure maths, parsing, layouts, limits and image checks: nothing but the CPU
#   render/     renders on OSMesa compared with an independent CPU reference, and golden images
#   cli/        envmap-render as a user runs it: exit statuses and error messages
#   desktop/    the envmap window under Xvfb
#   web/        the course page in headless Chromium
#   tools/      what the browser tests run (random cube maps, comparisons)
#   hardening/  limits, valgrind, fuzz regressions
#   install/    an installed copy that renders with the build and source trees out of reach
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(envmap_test_support STATIC support/test_support.cpp support/process.cpp)
target_include_directories(envmap_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(envmap_test_support PUBLIC envmap_files GTest::gtest PRIVATE envmap_warnings)
target_compile_definitions(envmap_test_support PUBLIC
  ENVMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ENVMAP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  ENVMAP_RENDER_EXE="$<TARGET_FILE:envmap-render>")

file(GLOB core_tests CONFIGURE_DEPENDS core/*.cpp)
add_executable(envmap_core_tests ${core_tests})
target_link_libraries(envmap_core_tests PRIVATE envmap_test_support envmap_reference GTest::gtest_main envmap_warnings)
gtest_discover_tests(envmap_core_tests)

# The core takes bytes, never files: its library refers to no file or folder function at all.
add_test(NAME core_library_has_no_file_access
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIBRARY=$<TARGET_FILE:envmap_core>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/core/no_file_access.cmake)

# The independent CPU reference (tests/render/reference.cpp) is a library of its own, so that the
# desktop and web suites compare against the same reference.
add_library(envmap_reference STATIC render/reference.cpp render/ibl_reference.cpp)
target_include_directories(envmap_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(envmap_reference PUBLIC envmap_core envmap_test_support PRIVATE envmap_warnings)

# The GL side of the render suites (render/gl_fixture.hpp): one OSMesa context and renderer for the
# run, a target per frame size, frames drawn and read back.
add_library(envmap_gl_fixture STATIC render/gl_fixture.cpp)
target_include_directories(envmap_gl_fixture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(envmap_gl_fixture PUBLIC envmap_headless envmap_native GTest::gtest PRIVATE envmap_warnings)

# The render suites, each drawn on OSMesa with the fixture above: the parts against the CPU reference
# and golden images (render), exposure, tone maps, HDR environments and the debug views (tone_view),
# one-file environments: panoramas, crosses, strips; PNG, JPEG, .hdr (environment_render), and the
# HDR showcase, textures/sunsky.hdr from the data folder: the sun in the mirror at EV 0 and -8
# (showcase). They read the shaders and default textures as the programs do: from share/envmap
# beside their own folder (build/native/tests -> build/native/share/envmap).
foreach(suite render tone_view environment_render showcase lighting_render room_render moon_render)
  add_executable(envmap_${suite}_tests render/${suite}_test.cpp)
  target_link_libraries(envmap_${suite}_tests PRIVATE envmap_test_support envmap_reference envmap_gl_fixture
                        GTest::gtest_main envmap_warnings)
  add_dependencies(envmap_${suite}_tests envmap_data)
  gtest_discover_tests(envmap_${suite}_tests DISCOVERY_TIMEOUT 60)
endforeach()

add_executable(envmap_cli_tests cli/render_cli_test.cpp cli/compare_cli_test.cpp)
target_link_libraries(envmap_cli_tests PRIVATE envmap_test_support envmap_reference GTest::gtest_main envmap_warnings)
add_dependencies(envmap_cli_tests envmap-render)
gtest_discover_tests(envmap_cli_tests)

foreach(suite desktop tools web hardening install)
  add_subdirectory(${suite})
endforeach()
