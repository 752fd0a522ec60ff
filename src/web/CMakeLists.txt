# The course page: the core and the renderer compiled to WebGL2, plus the page in web/, the shader
# files and the textures, all in one folder that any static file server can serve as it is:
#   build/web/site/index.html style.css main.js envmap.wasm shaders/ textures/ (and what comes later)
set(ENVMAP_SITE_DIR "${PROJECT_BINARY_DIR}/site" CACHE PATH "Where the page is assembled")

add_executable(envmap_web main.cpp libc_overrides.cpp js_math.cpp)
target_link_libraries(envmap_web PRIVATE envmap_gl envmap_warnings)
set_target_properties(envmap_web PROPERTIES
  OUTPUT_NAME envmap-named
  SUFFIX ".wasm"
  RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
# A standalone module (envmap.wasm alone, no Emscripten JS runtime): web/main.js instantiates it
# with its own glue, which forwards the renderer's GL calls to the canvas's WebGL2 context, the
# Math functions (js_math.cpp) and the few calls of main.cpp and gl.cpp. Undefined symbols become
# imports (ERROR_ON_UNDEFINED_SYMBOLS=0): one the glue lacks fails the instantiation, with the
# import's name, and every browser test with it. Small output (see web/size-report.mjs): -Oz, no
# file system, no main() (--no-entry: a reactor, whose _initialize the glue calls), emmalloc, and
# a small strtof (libc_overrides.cpp). Linked with its functions' names (--profiling-funcs: the
# same code, plus a names section), which web/split.mjs needs and takes out (below).
# Binaryen's inlining, tuned for the split: a function with one caller is inlined only if it is
# at most 32 bytes (its default inlines any size, which put the out-of-line, cold message code back
# into the functions every first frame runs), and any function of at most 6 bytes is (default 2).
# Measured with bench/floor.mjs --write for each pair (first module, gzip -9): defaults 23,291 B;
# one caller 20: 22,089; 20 and 6: 21,309; 32 and 6: 21,260; 50 and 6: 21,347; 32 and 12: 22,157.
target_link_options(envmap_web PRIVATE
  -Oz --no-entry --profiling-funcs -sSTANDALONE_WASM -sERROR_ON_UNDEFINED_SYMBOLS=0 -sWARN_ON_UNDEFINED_SYMBOLS=0
  -sFILESYSTEM=0 -sALLOW_MEMORY_GROWTH=1 -sMALLOC=emmalloc -sSUPPORT_ERRNO=0
  -sBINARYEN_EXTRA_PASSES=--one-caller-inline-max-function-size=32,--always-inline-max-function-size=6
  "-sEXPORTED_FUNCTIONS=['_malloc','_free']")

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

# The page's own files, the shaders (fetched by the page and shown in it) and the textures.
set(site_files)
function(envmap_copy_to_site source destination)
  add_custom_command(OUTPUT "${ENVMAP_SITE_DIR}/${destination}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${source}" "${ENVMAP_SITE_DIR}/${destination}"
    DEPENDS "${source}" VERBATIM)
  set(site_files ${site_files} "${ENVMAP_SITE_DIR}/${destination}" PARENT_SCOPE)
endfunction()

# The core's data that the page's JavaScript needs (site_constants.cpp, run with node at build
# time): what the first frame needs before the wasm is in, written into index.html's head, and
# constants.js, the module of the core's constants for the scripts that come after it.
add_executable(envmap_site_constants site_constants.cpp)
target_link_libraries(envmap_site_constants PRIVATE envmap_core envmap_warnings)
# .cjs: the repository's package.json makes .js files ES modules, and this is a classic node script.
set_target_properties(envmap_site_constants PROPERTIES SUFFIX ".cjs")
target_link_options(envmap_site_constants PRIVATE -O1 -sENVIRONMENT=node -sFILESYSTEM=0 -sSINGLE_FILE=1)
set(site_constants "${PROJECT_BINARY_DIR}/site_constants.json")
find_program(ENVMAP_NODE_EXECUTABLE node REQUIRED)
add_custom_command(OUTPUT "${site_constants}"
  COMMAND ${ENVMAP_NODE_EXECUTABLE} $<TARGET_FILE:envmap_site_constants> > "${site_constants}"
  DEPENDS envmap_site_constants VERBATIM)
add_custom_command(OUTPUT "${ENVMAP_SITE_DIR}/constants.js"
  COMMAND ${ENVMAP_NODE_EXECUTABLE} $<TARGET_FILE:envmap_site_constants> --module > "${ENVMAP_SITE_DIR}/constants.js"
  DEPENDS envmap_site_constants VERBATIM)
list(APPEND site_files "${ENVMAP_SITE_DIR}/constants.js")

# The page's files go in minified (web/assemble.mjs; web/ keeps the sources as they are).
set(assemble "${PROJECT_SOURCE_DIR}/web/assemble.mjs")
function(envmap_assemble kind source destination)
  add_custom_command(OUTPUT "${ENVMAP_SITE_DIR}/${destination}"
    COMMAND ${ENVMAP_NODE_EXECUTABLE} "${assemble}" ${kind} "${source}" "${ENVMAP_SITE_DIR}/${destination}" ${ARGN}
    DEPENDS "${source}" "${assemble}" "${PROJECT_SOURCE_DIR}/web/names.mjs" ${ARGN} WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" VERBATIM)
  set(site_files ${site_files} "${ENVMAP_SITE_DIR}/${destination}" PARENT_SCOPE)
endfunction()
envmap_assemble(html "${PROJECT_SOURCE_DIR}/web/index.html" "index.html" "${site_constants}")
envmap_assemble(css "${PROJECT_SOURCE_DIR}/web/style.css" "style.css")
envmap_assemble(css "${PROJECT_SOURCE_DIR}/web/later.css" "later.css")  # with web/controls.js
# With the wasm's short names for its imports and exports (web/names.mjs; names.json from the split).
set(page_names "${PROJECT_BINARY_DIR}/names.json")
foreach(file main.js controls.js check.js environment.js webgpu.js side-by-side.js)
  envmap_assemble(js "${PROJECT_SOURCE_DIR}/web/${file}" "${file}" "${page_names}")
endforeach()
# envmap.vert's and envmap.frag's first-frame copies for each part, in one file
# (shaders/first/PART/envmap.glsl), with only the code of the MODEs that part's first frame draws
# (the core says which: site_constants --first-modes).
foreach(part RANGE 1 6)  # core/frame.hpp's kPartCount
  set(modes "${PROJECT_BINARY_DIR}/first-modes-${part}.txt")
  add_custom_command(OUTPUT "${modes}"
    COMMAND ${ENVMAP_NODE_EXECUTABLE} $<TARGET_FILE:envmap_site_constants> --first-modes ${part} > "${modes}"
    DEPENDS envmap_site_constants VERBATIM)
  envmap_assemble(glsl "${PROJECT_SOURCE_DIR}/shaders/envmap.vert" "shaders/first/${part}/envmap.glsl" "${modes}"
                  "${PROJECT_SOURCE_DIR}/shaders/envmap.frag")
endforeach()
# The shader editor, with CodeMirror from node_modules (npm ci), bundled into one module that the
# page loads only when asked for.
add_custom_command(OUTPUT "${ENVMAP_SITE_DIR}/editor.js"
  COMMAND ${ENVMAP_NODE_EXECUTABLE} "${PROJECT_SOURCE_DIR}/web/bundle-editor.mjs" "${ENVMAP_SITE_DIR}/editor.js"
    DEPENDS "${PROJECT_SOURCE_DIR}/web/editor.js" "${PROJECT_SOURCE_DIR}/web/check.js" "${PROJECT_SOURCE_DIR}/web/bundle-editor.mjs"
            "${PROJECT_SOURCE_DIR}/package-lock.json"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" VERBATIM)
list(APPEND site_files "${ENVMAP_SITE_DIR}/editor.js")
# "Download these faces", with fflate (npm ci) for the .zip: loaded only when asked for.
add_custom_command(OUTPUT "${ENVMAP_SITE_DIR}/download.js"
  COMMAND ${ENVMAP_NODE_EXECUTABLE} "${PROJECT_SOURCE_DIR}/web/bundle-editor.mjs" "${ENVMAP_SITE_DIR}/download.js" download.js
    DEPENDS "${PROJECT_SOURCE_DIR}/web/download.js" "${PROJECT_SOURCE_DIR}/web/bundle-editor.mjs"
            "${PROJECT_SOURCE_DIR}/package-lock.json"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" VERBATIM)
list(APPEND site_files "${ENVMAP_SITE_DIR}/download.js")
# Part 6's controls and section, which web/controls.js puts into the page after the first frame.
envmap_copy_to_site("${PROJECT_SOURCE_DIR}/web/part6.html" "part6.html")
# mistakes.frag: the picture check's named look-up mistakes; lab/: "Try it yourself"'s starting shaders.
foreach(file envmap.vert envmap.frag prefilter.frag envmap.wgsl prefilter.wgsl mistakes.frag mistakes.wgsl
             lab/part1.frag lab/part2.frag lab/part3.frag lab/part4.frag
             lab/part1.wgsl lab/part2.wgsl lab/part3.wgsl lab/part4.wgsl)
  envmap_copy_to_site("${PROJECT_SOURCE_DIR}/shaders/${file}" "shaders/${file}")
endforeach()
file(GLOB_RECURSE textures CONFIGURE_DEPENDS RELATIVE "${PROJECT_SOURCE_DIR}"
  "${PROJECT_SOURCE_DIR}/textures/*.png" "${PROJECT_SOURCE_DIR}/textures/*.jpg" "${PROJECT_SOURCE_DIR}/textures/*.jpeg"
  "${PROJECT_SOURCE_DIR}/textures/*.hdr"
  "${PROJECT_SOURCE_DIR}/textures/*.txt" "${PROJECT_SOURCE_DIR}/textures/*.md")
foreach(file ${textures})
  envmap_copy_to_site("${PROJECT_SOURCE_DIR}/${file}" "${file}")
endforeach()
# envmap.wasm in two: what the first frame runs (envmap.wasm), and the functions it never runs
# (web/later-functions.txt, which `node bench/floor.mjs --write` makes from the page's own runs) in
# envmap-later.wasm, which web/main.js loads after the first frame, or the moment one of them is
# first called. Binaryen's wasm-split (Debian's binaryen, which emscripten depends on).
find_program(ENVMAP_WASM_SPLIT wasm-split REQUIRED)
set(split "${PROJECT_SOURCE_DIR}/web/split.mjs")
set(later_functions "${PROJECT_SOURCE_DIR}/web/later-functions.txt")
# Then both get short names for their imports and exports, in names.json for the scripts (web/names.mjs).
add_custom_command(OUTPUT "${ENVMAP_SITE_DIR}/envmap.wasm" "${ENVMAP_SITE_DIR}/envmap-later.wasm" "${page_names}"
  COMMAND ${ENVMAP_NODE_EXECUTABLE} "${split}" "${ENVMAP_WASM_SPLIT}" $<TARGET_FILE:envmap_web> "${later_functions}"
          "${ENVMAP_SITE_DIR}/envmap.wasm" "${ENVMAP_SITE_DIR}/envmap-later.wasm" "${page_names}"
  DEPENDS envmap_web "${split}" "${PROJECT_SOURCE_DIR}/web/names.mjs" "${later_functions}" VERBATIM)
list(APPEND site_files "${ENVMAP_SITE_DIR}/envmap.wasm" "${ENVMAP_SITE_DIR}/envmap-later.wasm")
add_custom_target(envmap_site ALL DEPENDS ${site_files})
add_dependencies(envmap_site envmap_environment)
