# The desktop window, as a user drives it: its command line (no display needed) and the window
# itself under X (xvfb-run), with real input from xdotool. Window tests skip when DISPLAY is unset.
add_executable(envmap_desktop_tests options_test.cpp window_test.cpp)
target_link_libraries(envmap_desktop_tests PRIVATE envmap_desktop envmap_test_support envmap_reference
                      GTest::gtest_main envmap_warnings)
target_compile_definitions(envmap_desktop_tests PRIVATE ENVMAP_DESKTOP_EXE="$<TARGET_FILE:envmap>")
add_dependencies(envmap_desktop_tests envmap envmap-render)
# Keys and the pointer go to whichever window has the focus: one window test at a time.
set(desktop_test_properties RESOURCE_LOCK envmap_x_display TIMEOUT 120)
# Under ASan (the asan preset), the window's process is checked without LeakSanitizer: on kernel
# 6.18.44-fc-v2633, LSan's tracer (which stops every thread at exit to scan for leaks) dies of
# SIGSEGV in the runs that resize the window (WideWindowKeepsTheSphereRound, FAndF11ToggleFullscreen;
# "Tracer caught signal 11", exit 1), at b7edb4a as now, while these passed on the kernel before.
# AddressSanitizer itself still checks every access; the leaks of the code the window shares with
# envmap-render are checked by the render and CLI suites.
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  list(APPEND desktop_test_properties ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
endif()
gtest_discover_tests(envmap_desktop_tests PROPERTIES ${desktop_test_properties})
