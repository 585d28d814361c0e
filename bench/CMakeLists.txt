# The benchmarks' smoke test: both scripts run (the thermal one on small meshes) and print every table they
# document, and every run converges; the figures themselves are not checked.
add_test(NAME bench_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bench_smoke.sh ${PROJECT_BINARY_DIR})
set_tests_properties(bench_smoke PROPERTIES LABELS "bench;mpi;np2" PROCESSORS 2 TIMEOUT 900)
