# An installed copy: `cmake --install` into a scratch prefix, the prefix moved elsewhere, and the
# installed envmap-render run from an unrelated folder with the build's data folder out of its
# reach; its picture is compared with the golden images.
add_executable(envmap_install_tests install_test.cpp)
target_link_libraries(envmap_install_tests PRIVATE envmap_test_support GTest::gtest_main envmap_warnings)
target_compile_definitions(envmap_install_tests PRIVATE
  ENVMAP_BUILD_DIR="${PROJECT_BINARY_DIR}" ENVMAP_CMAKE="${CMAKE_COMMAND}")
add_dependencies(envmap_install_tests envmap-render envmap envmap_data)
gtest_discover_tests(envmap_install_tests PROPERTIES TIMEOUT 120)
