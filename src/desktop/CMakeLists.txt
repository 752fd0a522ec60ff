# The desktop shell: a GLFW window on native OpenGL, driven by mouse and keyboard.
find_package(glfw3 3.3 REQUIRED)

# What the shell decides without a window (its command line, the GL version check), as a library
# so that tests/desktop can check it directly.
add_library(envmap_desktop STATIC desktop_options.cpp gl_version.cpp)
target_include_directories(envmap_desktop PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(envmap_desktop PUBLIC envmap_core PRIVATE envmap_warnings)

add_executable(envmap main.cpp app.cpp window.cpp)
target_link_libraries(envmap PRIVATE envmap_desktop envmap_native glfw envmap_warnings)
