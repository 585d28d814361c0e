# -DHOTM_SANITIZE=address,undefined: every target (libhotm, the drivers, the unit tests, test plugins) built
# with these sanitizers (GCC or Clang; any list -fsanitize= takes). UBSan findings abort (no recovery), so a
# finding fails the test that met it. docs/testing.md ("Sanitizers and fuzzing") says how to run the tests.
# -DHOTM_FUZZ=ON (Clang only): libhotm instrumented for libFuzzer and the harnesses of unit_tests/fuzz built.
include_guard(GLOBAL)
set(HOTM_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
option(HOTM_FUZZ "Build the libFuzzer harnesses (unit_tests/fuzz; needs Clang)" OFF)
if(HOTM_SANITIZE)
  add_compile_options(-fsanitize=${HOTM_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${HOTM_SANITIZE})
  if(HOTM_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()
if(HOTM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HOTM_FUZZ needs Clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                        "-DCMAKE_C_COMPILER=clang (Debian: apt-get install clang)")
  endif()
  # Coverage feedback from the code under test; the harnesses add -fsanitize=fuzzer (libFuzzer's main).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
