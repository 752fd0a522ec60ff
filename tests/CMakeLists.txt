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

# The independent CPU reference (tests/render/reference.cpp) is a library of its own, so that the
# desktop and web suites compare against the same reference.
set(reference_source ${CMAKE_CURRENT_SOURCE_DIR}/render/reference.cpp)
if(EXISTS ${reference_source})
  add_library(envmap_reference STATIC ${reference_source})
  target_include_directories(envmap_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(envmap_reference PUBLIC envmap_core envmap_test_support PRIVATE envmap_warnings)
endif()

file(GLOB render_tests CONFIGURE_DEPENDS render/*.cpp)
list(REMOVE_ITEM render_tests ${reference_source})
if(render_tests)
  add_executable(envmap_render_tests ${render_tests})
  target_link_libraries(envmap_render_tests PRIVATE envmap_test_support envmap_headless envmap_native
                        GTest::gtest_main envmap_warnings)
  if(TARGET envmap_reference)
    target_link_libraries(envmap_render_tests PRIVATE envmap_reference)
  endif()
  gtest_discover_tests(envmap_render_tests DISCOVERY_TIMEOUT 60)
endif()

file(GLOB cli_tests CONFIGURE_DEPENDS cli/*.cpp)
if(cli_tests)
  add_executable(envmap_cli_tests ${cli_tests})
  target_link_libraries(envmap_cli_tests PRIVATE envmap_test_support GTest::gtest_main envmap_warnings)
  add_dependencies(envmap_cli_tests envmap-render)
  gtest_discover_tests(envmap_cli_tests)
endif()

# Suites that other issues add, each with its own CMakeLists.txt (desktop under Xvfb, web tools).
foreach(suite desktop tools web hardening)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
