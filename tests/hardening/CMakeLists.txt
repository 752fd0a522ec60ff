# Hardening:
#   envmap_hardening_tests  texture limits enforced from the headers, before anything is allocated
#   valgrind.*              one headless render per backend under valgrind memcheck (plain builds)
#   fuzz_regression.*       the fuzz targets' kept crash inputs, replayed (../../fuzz)
add_executable(envmap_hardening_tests limits_test.cpp)
target_link_libraries(envmap_hardening_tests PRIVATE envmap_test_support envmap_native GTest::gtest_main
                      envmap_warnings)
add_dependencies(envmap_hardening_tests envmap-render)
gtest_discover_tests(envmap_hardening_tests)

add_subdirectory(${PROJECT_SOURCE_DIR}/fuzz ${CMAKE_BINARY_DIR}/fuzz)

# The asan test preset preloads this shim into every test process: it keeps Mesa's EGL/GLX drivers
# loaded until exit, so that LeakSanitizer sees their caches as reachable (see the file).
if(CMAKE_C_FLAGS MATCHES "-fsanitize=[^ ]*address")
  add_library(envmap_keep_gl_drivers SHARED ${PROJECT_SOURCE_DIR}/tests/sanitizers/keep_gl_drivers.c)
  target_compile_options(envmap_keep_gl_drivers PRIVATE -fno-sanitize=all)
  target_link_options(envmap_keep_gl_drivers PRIVATE -fno-sanitize=all)
  target_link_libraries(envmap_keep_gl_drivers PRIVATE ${CMAKE_DL_LIBS})
  set_target_properties(envmap_keep_gl_drivers PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/sanitizers)
endif()

# Valgrind and the sanitizers do not mix: memcheck runs on the plain build only, one render of
# part 4 (every texture path) on each backend (--keep-debuginfo: EGL unloads the driver before the
# leak check, and the suppressions match its file name). tests/sanitizers/mesa.supp lists the Mesa-internal
# leaks it forgives, with the reasons; any other error fails the test (exit status 99).
find_program(VALGRIND_EXE valgrind)
if(VALGRIND_EXE AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  foreach(backend osmesa egl)
    add_test(NAME valgrind.render_part4_${backend}
      COMMAND ${VALGRIND_EXE} --tool=memcheck --error-exitcode=99 --track-origins=yes --keep-debuginfo=yes
              --leak-check=full --show-leak-kinds=definite --errors-for-leak-kinds=definite
              --suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/mesa.supp
              $<TARGET_FILE:envmap-render> --backend ${backend} --part 4 --size 64x64 --subdivisions 3
              --output ${CMAKE_CURRENT_BINARY_DIR}/valgrind_part4_${backend}.png)
    set_tests_properties(valgrind.render_part4_${backend} PROPERTIES LABELS "valgrind" TIMEOUT 300)
  endforeach()
endif()
