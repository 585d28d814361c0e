# libFuzzer harnesses of the readers a user's files reach (-DHOTM_FUZZ=ON, Clang; docs/testing.md).
# Each runs as `build/unit_tests/fuzz/<harness> <corpus dir> [seed dirs] -max_total_time=S`; run_fuzz.sh runs all.
foreach(_h xml_input gmsh_reader particle_csv scan_path)
  add_executable(fuzz_${_h} fuzz_${_h}.cpp)
  target_link_libraries(fuzz_${_h} PRIVATE hotm)
  target_link_options(fuzz_${_h} PRIVATE -fsanitize=fuzzer)
  target_compile_options(fuzz_${_h} PRIVATE -fsanitize=fuzzer)
  # The committed corpus replayed once (every input executed, no mutation): a few seconds in all.
  add_test(NAME fuzz_replay_${_h}
    COMMAND $<TARGET_FILE:fuzz_${_h}> -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_h})
  set_tests_properties(fuzz_replay_${_h} PROPERTIES LABELS "fuzz")
  if(TARGET hotm_sanitize_stage)   # the sanitizer stage of scripts/hotm-test replays the corpora too
    add_dependencies(hotm_sanitize_stage fuzz_${_h})
    set_tests_properties(fuzz_replay_${_h} PROPERTIES ENVIRONMENT "${HOTM_SANITIZER_ENV}")
  endif()
endforeach()
