# The browser tests: node's test runner drives headless Chromium (playwright-core, Debian's
# /usr/bin/chromium, WebGL2 on SwiftShader) over the course page that the web preset builds into
# build/web/site. They compare the page's renders with envmap-render and the CPU reference through
# envmap-web-tool. scripts/test installs playwright-core (npm ci) and builds the web preset first;
# run alone, the test is skipped (exit 77) when either is missing, unless ENVMAP_REQUIRE_WEB=1.
find_program(ENVMAP_NODE node)
set(ENVMAP_WEB_SITE "${PROJECT_SOURCE_DIR}/build/web/site" CACHE PATH "The course page the browser tests open")
if(NOT ENVMAP_NODE)
  message(STATUS "tests/web: needs node; the browser tests are not registered")
  return()
endif()
add_test(NAME web_browser_tests
  COMMAND ${ENVMAP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/run.mjs
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(web_browser_tests PROPERTIES
  ENVIRONMENT "ENVMAP_WEB_SITE=${ENVMAP_WEB_SITE};ENVMAP_RENDER_EXE=$<TARGET_FILE:envmap-render>;ENVMAP_WEB_TOOL=$<TARGET_FILE:envmap-web-tool>"
  SKIP_RETURN_CODE 77
  TIMEOUT 900
  RESOURCE_LOCK envmap_cpu_heavy)
add_dependencies(envmap-web-tool envmap-render)
