# Fuzzing (included from tests/hardening).
#   fuzz_images  bytes -> decoded, validated cube map or normal map (fuzz_images.cpp)
#   fuzz_text    every textual input: values, command lines, URL queries (fuzz_text.cpp)
#
# Every native build gets <target>_replay, the target's entry point behind a plain main(), and
# replays the kept crash inputs of fuzz/regressions/<target>/ as ordinary tests (label "fuzz").
# The libFuzzer binaries themselves need clang: the `fuzz` preset (clang-14, ENVMAP_FUZZ=ON, the
# whole project built with -fsanitize=fuzzer-no-link,address,undefined) builds them and adds the
# short runs (label "fuzz-short", FUZZ_SECONDS each). scripts/fuzz runs them for longer.
option(ENVMAP_FUZZ "Build the libFuzzer targets (clang only; see the fuzz preset)" OFF)
set(FUZZ_SECONDS 60 CACHE STRING "Seconds of each short fuzz run in the fuzz preset's tests")
# The short runs are part of the test suite, so they start from the same random seed every time: a
# faster machine gets further along the same sequence of inputs, not onto a different one. The long
# runs of scripts/fuzz take a fresh seed each time, to explore.
set(FUZZ_SEED 1 CACHE STRING "libFuzzer -seed of the short fuzz runs")

if(ENVMAP_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ENVMAP_FUZZ=ON needs clang (libFuzzer): configure with the fuzz preset, "
                      "or -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
endif()

set(seeds_dir ${CMAKE_CURRENT_BINARY_DIR}/seeds)
if(ENVMAP_FUZZ)
  add_custom_command(OUTPUT ${seeds_dir}/stamp
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${seeds_dir}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.sh ${seeds_dir}
    COMMAND ${CMAKE_COMMAND} -E touch ${seeds_dir}/stamp
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.sh
    COMMENT "Making the fuzz seeds")
  add_custom_target(fuzz_seeds ALL DEPENDS ${seeds_dir}/stamp)
endif()

foreach(target fuzz_images fuzz_text)
  add_executable(${target}_replay ${target}.cpp replay_main.cpp)
  target_link_libraries(${target}_replay PRIVATE envmap_files envmap_warnings)

  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}/*)
  foreach(input ${inputs})
    get_filename_component(input_name ${input} NAME)
    add_test(NAME fuzz_regression.${target}.${input_name} COMMAND ${target}_replay ${input})
    set_tests_properties(fuzz_regression.${target}.${input_name} PROPERTIES LABELS "fuzz" TIMEOUT 60)
  endforeach()

  if(ENVMAP_FUZZ)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE envmap_files envmap_warnings)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(${target} fuzz_seeds)
    # The short run: new inputs go to the corpus folder (kept between runs), crashes to artifacts/.
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${target})
    set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/)
    file(MAKE_DIRECTORY ${corpus} ${artifacts})
    add_test(NAME fuzz_short.${target}
      COMMAND ${target} -seed=${FUZZ_SEED} -max_total_time=${FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
              -dict=${CMAKE_CURRENT_SOURCE_DIR}/${target}.dict -artifact_prefix=${artifacts}
              ${corpus} ${seeds_dir}/${target})
    set_tests_properties(fuzz_short.${target} PROPERTIES LABELS "fuzz-short" TIMEOUT 600)
  endif()
endforeach()
