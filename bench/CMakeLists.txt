# envmap-bench: the headless renderer's warm frame times, measured inside one process (bench/run.mjs
# runs it; it is not a test). Uses the same libraries as envmap-render.
add_executable(envmap-bench native_bench.cpp)
target_include_directories(envmap-bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(envmap-bench PRIVATE envmap_headless envmap_native envmap_warnings)
add_dependencies(envmap-bench envmap_data)
