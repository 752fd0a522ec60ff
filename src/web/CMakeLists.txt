# The course page: the core and the renderer compiled to WebGL2, plus the page in web/, the shader
# files and the textures, all in one folder that any static file server can serve as it is:
#   build/web/site/index.html style.css main.js envmap.js envmap.wasm shaders/ textures/
set(ENVMAP_SITE_DIR "${PROJECT_BINARY_DIR}/site" CACHE PATH "Where the page is assembled")

add_executable(envmap_web main.cpp libc_overrides.cpp)
target_link_libraries(envmap_web PRIVATE envmap_gl envmap_warnings)
set_target_properties(envmap_web PROPERTIES
  OUTPUT_NAME envmap
  SUFFIX ".js"
  RUNTIME_OUTPUT_DIRECTORY "${ENVMAP_SITE_DIR}")
# Small output (see web/size-report): -Oz, no file system, no closure (Debian's is too old), WebGL2
# only, no main() (web/main.js calls the EMSCRIPTEN_KEEPALIVE functions of main.cpp), the
# browser's Math for sin/cos/tan (musl's float range reduction alone was 5 KB for a few calls a
# frame) and a small strtof (libc_overrides.cpp).
target_link_options(envmap_web PRIVATE
  -Oz --no-entry
  -sENVIRONMENT=web -sFILESYSTEM=0 -sMODULARIZE=1 -sEXPORT_NAME=createEnvmap
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sGL_SUPPORT_AUTOMATIC_ENABLE_EXTENSIONS=0 -sGL_EXTENSIONS_IN_PREFIXED_FORMAT=0
  -sGL_TRACK_ERRORS=0 -sGL_POOL_TEMP_BUFFERS=0
  -sALLOW_MEMORY_GROWTH=1 -sMALLOC=emmalloc -sJS_MATH=1
  -sTEXTDECODER=2 -sDYNAMIC_EXECUTION=0 -sSUPPORT_ERRNO=0 "-sINCOMING_MODULE_JS_API=[]"
  -sHTML5_SUPPORT_DEFERRING_USER_SENSITIVE_REQUESTS=0
  "-sEXPORTED_RUNTIME_METHODS=['ccall','UTF8ToString','HEAPU8']")

# The second module, fetched only when an environment needs it (web/environment.js): one file as
# the whole environment (panoramas, crosses, strips) and Radiance .hdr faces, decoded and converted
# by the core, as natively. An ES module (web/environment.js imports it); -O3, as its work is a loop
# over every texel of the faces, and its size is not the first frame's.
add_executable(envmap_environment environment.cpp libc_overrides.cpp)
target_link_libraries(envmap_environment PRIVATE envmap_core envmap_warnings)
set_target_properties(envmap_environment PROPERTIES
  OUTPUT_NAME envmap-environment
  SUFFIX ".js"
  RUNTIME_OUTPUT_DIRECTORY "${ENVMAP_SITE_DIR}")
target_link_options(envmap_environment PRIVATE
  -O3 --no-entry
  -sENVIRONMENT=web -sFILESYSTEM=0 -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createEnvironment
  -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=2GB -sMALLOC=emmalloc -sJS_MATH=1
  -sTEXTDECODER=2 -sDYNAMIC_EXECUTION=0 -sSUPPORT_ERRNO=0 "-sINCOMING_MODULE_JS_API=[]"
  "-sEXPORTED_RUNTIME_METHODS=['ccall','HEAPU8']")
add_dependencies(envmap_web envmap_environment)

# The page's own files, the shaders (fetched by the page and shown in it) and the textures.
set(site_files)
function(envmap_copy_to_site source destination)
  add_custom_command(OUTPUT "${ENVMAP_SITE_DIR}/${destination}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${source}" "${ENVMAP_SITE_DIR}/${destination}"
    DEPENDS "${source}" VERBATIM)
  set(site_files ${site_files} "${ENVMAP_SITE_DIR}/${destination}" PARENT_SCOPE)
endfunction()

# The page's JS and CSS go in without their comments (web/strip-comments.mjs; web/ keeps them).
find_program(ENVMAP_NODE_EXECUTABLE node)
envmap_copy_to_site("${PROJECT_SOURCE_DIR}/web/index.html" "index.html")
foreach(file style.css main.js check.js environment.js webgpu.js)
  set(source "${PROJECT_SOURCE_DIR}/web/${file}")
  if(ENVMAP_NODE_EXECUTABLE)
    add_custom_command(OUTPUT "${ENVMAP_SITE_DIR}/${file}"
      COMMAND ${ENVMAP_NODE_EXECUTABLE} "${PROJECT_SOURCE_DIR}/web/strip-comments.mjs" "${source}" "${ENVMAP_SITE_DIR}/${file}"
      DEPENDS "${source}" "${PROJECT_SOURCE_DIR}/web/strip-comments.mjs" VERBATIM)
    list(APPEND site_files "${ENVMAP_SITE_DIR}/${file}")
  else()
    envmap_copy_to_site("${source}" "${file}")
  endif()
endforeach()
# The shader editor, with CodeMirror from node_modules (npm ci), bundled into one module that the
# page loads only when asked for.
if(ENVMAP_NODE_EXECUTABLE)
  add_custom_command(OUTPUT "${ENVMAP_SITE_DIR}/editor.js"
    COMMAND ${ENVMAP_NODE_EXECUTABLE} "${PROJECT_SOURCE_DIR}/web/bundle-editor.mjs" "${ENVMAP_SITE_DIR}/editor.js"
    DEPENDS "${PROJECT_SOURCE_DIR}/web/editor.js" "${PROJECT_SOURCE_DIR}/web/bundle-editor.mjs"
            "${PROJECT_SOURCE_DIR}/package-lock.json"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" VERBATIM)
  list(APPEND site_files "${ENVMAP_SITE_DIR}/editor.js")
endif()
foreach(file envmap.vert envmap.frag prefilter.frag envmap.wgsl)
  envmap_copy_to_site("${PROJECT_SOURCE_DIR}/shaders/${file}" "shaders/${file}")
endforeach()
file(GLOB_RECURSE textures CONFIGURE_DEPENDS RELATIVE "${PROJECT_SOURCE_DIR}"
  "${PROJECT_SOURCE_DIR}/textures/*.png" "${PROJECT_SOURCE_DIR}/textures/*.jpg" "${PROJECT_SOURCE_DIR}/textures/*.jpeg"
  "${PROJECT_SOURCE_DIR}/textures/*.hdr"
  "${PROJECT_SOURCE_DIR}/textures/*.txt" "${PROJECT_SOURCE_DIR}/textures/*.md")
foreach(file ${textures})
  envmap_copy_to_site("${PROJECT_SOURCE_DIR}/${file}" "${file}")
endforeach()
add_custom_target(envmap_site ALL DEPENDS ${site_files})
add_dependencies(envmap_web envmap_site)
