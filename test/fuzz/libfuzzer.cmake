# libFuzzer targets, built by clang (Debian's clang-14 and libclang-rt-14-dev) apart
# from the build's own compiler, with ASan and UBSan; ctest runs each for a few
# seconds (label fuzz; docs/bridge.md#fuzzing has the long runs). Without a clang that can
# link -fsanitize=fuzzer each fuzz test is still there, and fails saying what to install.
include_guard(GLOBAL)

find_program(KLOPFDOG_CLANGXX NAMES clang++-14 clang++)
# Why no fuzz target can be built ("" when they can); in the cache, so that every
# directory that includes this file sees it.
set(problem "")
if(NOT KLOPFDOG_CLANGXX)
  set(problem "clang++ not found: install the Debian packages clang-14 and libclang-rt-14-dev")
else()
  # clang without libclang-rt-14-dev compiles but cannot link the fuzzer's runtime.
  set(probe_dir ${CMAKE_BINARY_DIR}/libfuzzer-probe)
  file(MAKE_DIRECTORY ${probe_dir})
  file(WRITE ${probe_dir}/probe.cpp
       "#include <cstddef>\n#include <cstdint>\n"
       "extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND ${KLOPFDOG_CLANGXX} -fsanitize=fuzzer,address,undefined ${probe_dir}/probe.cpp
                          -o ${probe_dir}/probe
                  RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_VARIABLE probe_error)
  if(NOT probe_result EQUAL 0)
    set(problem "${KLOPFDOG_CLANGXX} cannot link -fsanitize=fuzzer: install the Debian package libclang-rt-14-dev")
  endif()
endif()
set(KLOPFDOG_FUZZ_PROBLEM "${problem}" CACHE INTERNAL "why the fuzz targets cannot be built")
if(KLOPFDOG_FUZZ_PROBLEM)
  message(WARNING "${KLOPFDOG_FUZZ_PROBLEM}; every fuzz test fails until then")
endif()

# klopfdog_fuzz_objects(VAR DIR dir SOURCES files... [STD c++20] [FLAGS flags...] [DEPENDS files or targets...])
# compiles each source once, instrumented as the fuzz binaries are, into DIR and sets VAR
# to the objects: the readers several fuzz binaries share are compiled once, not once per
# binary (one clang run per file, so the build runs them in parallel).
function(klopfdog_fuzz_objects var)
  cmake_parse_arguments(ARG "" "DIR;STD" "SOURCES;FLAGS;DEPENDS" ${ARGN})
  if(NOT ARG_STD)
    set(ARG_STD c++20)
  endif()
  set(objects "")
  if(KLOPFDOG_FUZZ_PROBLEM)
    set(${var} "" PARENT_SCOPE)
    return()
  endif()
  file(MAKE_DIRECTORY ${ARG_DIR})
  foreach(source IN LISTS ARG_SOURCES)
    get_filename_component(stem ${source} NAME_WE)
    set(object ${ARG_DIR}/${stem}.o)
    add_custom_command(
      OUTPUT ${object}
      COMMAND ${KLOPFDOG_CLANGXX} -std=${ARG_STD} -g -O1 -fsanitize=fuzzer-no-link,address,undefined
              -fno-sanitize-recover=all -Wall -Wextra -Werror ${ARG_FLAGS} -c ${source} -o ${object}
      DEPENDS ${source} ${ARG_DEPENDS}
      COMMENT "clang++ -fsanitize=fuzzer-no-link: ${stem}"
      COMMAND_EXPAND_LISTS VERBATIM)
    list(APPEND objects ${object})
  endforeach()
  set(${var} ${objects} PARENT_SCOPE)
endfunction()

# klopfdog_fuzz_test(NAME TEST test_name SOURCES files... SECONDS n SEEDS dir
#                    [STD c++20] [FLAGS compile flags...] [OBJECTS objects...] [LINK link flags...]
#                    [DEPENDS files or targets...] [LABELS labels...])
# builds bin/NAME from SOURCES and the OBJECTS of klopfdog_fuzz_objects and adds the test
# TEST: NAME on its seeds and a corpus of its own in the build tree for SECONDS, with
# libFuzzer's statistics (exec/s) in the log.
function(klopfdog_fuzz_test name)
  cmake_parse_arguments(ARG "" "TEST;SECONDS;SEEDS;STD" "SOURCES;FLAGS;OBJECTS;LINK;DEPENDS;LABELS" ${ARGN})
  if(NOT ARG_STD)
    set(ARG_STD c++20)
  endif()
  if(KLOPFDOG_FUZZ_PROBLEM)
    add_test(NAME ${ARG_TEST} COMMAND sh -c "echo \"$0\" >&2; exit 1" "${name}: ${KLOPFDOG_FUZZ_PROBLEM}")
    set_tests_properties(${ARG_TEST} PROPERTIES LABELS "${ARG_LABELS}")
    return()
  endif()
  set(binary ${CMAKE_BINARY_DIR}/bin/${name})
  add_custom_command(
    OUTPUT ${binary}
    COMMAND ${KLOPFDOG_CLANGXX} -std=${ARG_STD} -g -O1 -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=all -Wall -Wextra -Werror ${ARG_FLAGS} ${ARG_SOURCES} ${ARG_OBJECTS} ${ARG_LINK}
            -o ${binary}
    DEPENDS ${ARG_SOURCES} ${ARG_OBJECTS} ${ARG_DEPENDS}
    COMMENT "clang++ -fsanitize=fuzzer: ${name}"
    COMMAND_EXPAND_LISTS VERBATIM)
  add_custom_target(${name} ALL DEPENDS ${binary})
  # -timeout: an input that takes 5 s is a hang; -malloc_limit_mb: one allocation
  # of more than 256 MB is a bug, not a slow run.
  add_test(NAME ${ARG_TEST}
           COMMAND sh -c "mkdir -p \"$1\" && exec \"$0\" -max_total_time=$3 -print_final_stats=1 -timeout=5 -malloc_limit_mb=256 \"$1\" \"$2\""
                   ${binary} ${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus ${ARG_SEEDS} ${ARG_SECONDS})
  math(EXPR timeout "${ARG_SECONDS} + 60")
  set_tests_properties(${ARG_TEST} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${timeout})
endfunction()
