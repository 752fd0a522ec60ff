# The desktop window, as a user drives it: its command line (no display needed) and the window
# itself under X (xvfb-run), with real input from xdotool. Window tests skip when DISPLAY is unset.
add_executable(envmap_desktop_tests options_test.cpp window_test.cpp)
target_link_libraries(envmap_desktop_tests PRIVATE envmap_desktop envmap_test_support envmap_reference
                      GTest::gtest_main envmap_warnings)
target_compile_definitions(envmap_desktop_tests PRIVATE ENVMAP_DESKTOP_EXE="$<TARGET_FILE:envmap>")
add_dependencies(envmap_desktop_tests envmap envmap-render)
# Keys and the pointer go to whichever window has the focus: one window test at a time.
gtest_discover_tests(envmap_desktop_tests PROPERTIES RESOURCE_LOCK envmap_x_display TIMEOUT 120)
