# Analytic verification suites, run by verification/hotm-verify (see verification/README.md).
#
#   verify_conduction       the conduction suite at the CI level on 1 and 2 ranks with this build's hotm
#   verify_conduction_long  the same at the long level (finer resolutions; excluded by `ctest -LE long`)
#   verify_driver_selftest  hotm-verify fails what it must (selftest/test_hotm_verify.py)
#   verify_mechanics        the mechanics suite at the CI level on 1 and 2 ranks (budget ~4 min on 2 cores)
#   verify_mechanics_long   the same at the long level (finer resolutions; excluded by `ctest -LE long`)
#   verify_droplet          the droplet suite (surface tension) at the CI level on 1 and 2 ranks
#   verify_droplet_long     the same at the long level (the cube-to-sphere case and finer resolutions)
#   analytic_selftest       the self-test of the analytic reference solutions (lib/test_hotm_analytic.py)
#
# The driver needs numpy, h5py and matplotlib: Debian's /usr/bin/python3 has them (python3-numpy, python3-h5py,
# python3-matplotlib); another interpreter can be chosen with -DHOTM_VERIFY_PYTHON=...
if(EXISTS /usr/bin/python3)
  set(_hotm_verify_python_default /usr/bin/python3)
else()
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(_hotm_verify_python_default ${Python3_EXECUTABLE})
endif()
set(HOTM_VERIFY_PYTHON ${_hotm_verify_python_default} CACHE FILEPATH
    "Python interpreter (with numpy, h5py, matplotlib) for the verification driver")

# One launcher string for --mpiexec: "mpiexec --allow-run-as-root --oversubscribe" (HotmTesting.cmake).
string(JOIN " " HOTM_VERIFY_MPIEXEC ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS})

set(_hotm_verify ${HOTM_VERIFY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/hotm-verify)
# Each suite at its CI level (label "verification") and its long level (labels "long;verification").
foreach(suite conduction mechanics droplet)
  foreach(level ci long)
    if(level STREQUAL "ci")
      set(name verify_${suite})
      set(labels "verification")
      if(suite STREQUAL "conduction")
        set(timeout 1200)
      elseif(suite STREQUAL "droplet")
        set(timeout 900)
      else()
        set(timeout 600)
      endif()
    else()
      set(name verify_${suite}_long)
      set(labels "long;verification")
      set(timeout 14400)
    endif()
    # The droplet suite: the cube-to-sphere (c) and the oscillating drop (d) cost minutes even at their coarsest
    # meshes: long only.
    set(cases_arg "")
    if(suite STREQUAL "droplet" AND level STREQUAL "ci")
      set(cases_arg --cases a,b,e)
    endif()
    # The conduction suite's quasi-steady pool (i) does not converge over CI-sized meshes (its justification): long only.
    if(suite STREQUAL "conduction" AND level STREQUAL "ci")
      set(cases_arg --cases a,b,c,d,e,f,g,h)
    endif()
    add_test(NAME ${name}
      COMMAND ${_hotm_verify} --suite ${suite} --level ${level} --ranks 1,2 ${cases_arg}
              --hotm $<TARGET_FILE:hotm_exe> --mpiexec "${HOTM_VERIFY_MPIEXEC}"
              --output ${CMAKE_CURRENT_BINARY_DIR}/results/${suite}_${level})
    set_tests_properties(${name} PROPERTIES LABELS "${labels}" PROCESSORS 2 TIMEOUT ${timeout}
      ENVIRONMENT "OMPI_MCA_rmaps_base_oversubscribe=1;OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endforeach()

# The driver's own test: a launcher that ignores -np, a missing quantity, a tolerance claimed at every resolution,
# a zero error in an order fit, signed errors through zero and a case asserting nothing must each fail it.
add_test(NAME verify_driver_selftest
  COMMAND ${HOTM_VERIFY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/selftest/test_hotm_verify.py $<TARGET_FILE:hotm_exe>
          "${HOTM_VERIFY_MPIEXEC}")
set_tests_properties(verify_driver_selftest PROPERTIES LABELS "verification" PROCESSORS 2 TIMEOUT 900
  ENVIRONMENT "OMPI_MCA_rmaps_base_oversubscribe=1;OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1")

# The analytic module's own tests (lib/test_hotm_analytic.py, unittest).
add_test(NAME analytic_selftest
  COMMAND ${HOTM_VERIFY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/lib/test_hotm_analytic.py
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(analytic_selftest PROPERTIES LABELS "verification;analytic" TIMEOUT 600
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# The droplet suite's contact case (f, docs/contact.md) at the CI level on 1 and 2 ranks: its own test so that
# the droplet cases' list above stays as it is (the long level runs it with the suite).
add_test(NAME verify_droplet_contact
  COMMAND ${_hotm_verify} --suite droplet --level ci --ranks 1,2 --cases f
          --hotm $<TARGET_FILE:hotm_exe> --mpiexec "${HOTM_VERIFY_MPIEXEC}"
          --output ${CMAKE_CURRENT_BINARY_DIR}/results/droplet_contact_ci)
set_tests_properties(verify_droplet_contact PROPERTIES LABELS "verification" PROCESSORS 2 TIMEOUT 900
  ENVIRONMENT "OMPI_MCA_rmaps_base_oversubscribe=1;OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1")
