# Hardening (issue 5, native half):
#   envmap_hardening_tests  texture limits enforced from the headers, before anything is allocated
add_executable(envmap_hardening_tests limits_test.cpp)
target_link_libraries(envmap_hardening_tests PRIVATE envmap_test_support envmap_native GTest::gtest_main
                      envmap_warnings)
add_dependencies(envmap_hardening_tests envmap-render)
gtest_discover_tests(envmap_hardening_tests)
