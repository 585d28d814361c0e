add_executable(hotm_exe hotm.cpp)
set_target_properties(hotm_exe PROPERTIES OUTPUT_NAME hotm)
target_link_libraries(hotm_exe PRIVATE hotm)
install(TARGETS hotm_exe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_target_properties(hotm_exe PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Benchmark of the LME shape functions and the neighbour search (prints core-microseconds per material point).
add_executable(hotm_bench_lme hotm_bench_lme.cpp)
target_link_libraries(hotm_bench_lme PRIVATE hotm)

# Powder-bed generator: generates, compacts and writes a bed without simulating it (docs/powder_bed.md).
add_executable(hotm_powder hotm_powder.cpp)
set_target_properties(hotm_powder PROPERTIES OUTPUT_NAME hotm-powder)
target_link_libraries(hotm_powder PRIVATE hotm)
install(TARGETS hotm_powder RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_target_properties(hotm_powder PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# mpirun with HOTM's clean stop on SIGTERM/SIGINT/SIGHUP (Open MPI's own answer to them is exit 1; docs/restart.md).
configure_file(hotm-mpirun ${CMAKE_CURRENT_BINARY_DIR}/hotm-mpirun COPYONLY)
install(PROGRAMS hotm-mpirun DESTINATION ${CMAKE_INSTALL_BINDIR})
