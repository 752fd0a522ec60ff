# Tools that the browser tests (tests/web/) run: random cube maps in any layout, and the comparison
# of browser and native renders with the CPU reference, so that node needs no image library.
add_executable(envmap-web-tool web_tool.cpp)
target_link_libraries(envmap-web-tool PRIVATE envmap_reference envmap_test_support envmap_warnings)
