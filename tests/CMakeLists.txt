# Tests, split by what they need:
#   core/    pure maths, parsing, layouts and image checks: nothing but the CPU
#   render/  renders on OSMesa compared with an independent CPU reference, and golden images
#   cli/     envmap-render as a user runs it: exit statuses and error messages
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(envmap_test_support STATIC support/test_support.cpp)
target_include_directories(envmap_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(envmap_test_support PUBLIC envmap_core GTest::gtest PRIVATE envmap_warnings)
target_compile_definitions(envmap_test_support PUBLIC
  ENVMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ENVMAP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  ENVMAP_RENDER_EXE="$<TARGET_FILE:envmap-render>")

file(GLOB core_tests CONFIGURE_DEPENDS core/*.cpp)
if(core_tests)
  add_executable(envmap_core_tests ${core_tests})
  target_link_libraries(envmap_core_tests PRIVATE envmap_test_support GTest::gtest_main envmap_warnings)
  gtest_discover_tests(envmap_core_tests)
endif()

file(GLOB render_tests CONFIGURE_DEPENDS render/*.cpp)
if(render_tests)
  add_executable(envmap_render_tests ${render_tests})
  target_link_libraries(envmap_render_tests PRIVATE envmap_test_support envmap_headless envmap_native
                        GTest::gtest_main envmap_warnings)
  gtest_discover_tests(envmap_render_tests DISCOVERY_TIMEOUT 60)
endif()

file(GLOB cli_tests CONFIGURE_DEPENDS cli/*.cpp)
if(cli_tests)
  add_executable(envmap_cli_tests ${cli_tests})
  target_link_libraries(envmap_cli_tests PRIVATE envmap_test_support GTest::gtest_main envmap_warnings)
  add_dependencies(envmap_cli_tests envmap-render)
  gtest_discover_tests(envmap_cli_tests)
endif()
