# End-to-end tests of `vfsim sweep` (parameter studies): 2 variants × 2×2 grid of 5 ms runs
# on the M5 deck, a rerun, failing cases, an interruption by SIGINT and its resumption, and
# the shipped study files (checked, not run). About 20 s on 2 cores.
#   ctest -L sweep --output-on-failure
set(VFSIM_SWEEP_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/run_sweep_tests.py)
add_test(NAME sweep_studies
  COMMAND /usr/bin/python3 ${VFSIM_SWEEP_TESTS} $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/scratch -k study_errors,shipped,complete,rerun,failures,interrupt,reference)
set_tests_properties(sweep_studies PROPERTIES LABELS "sweep" TIMEOUT 300)

# The same study over two MPI ranks (mpirun -np 2) and as two --shard processes (a Slurm job
# array): the tables equal the one-machine sweep's byte for byte. About 10 s.
#   ctest -L mpi --output-on-failure
if(NOT TARGET vfsim_mpi)
  message(WARNING "vfsim: no MPI module, so the test sweep_mpi_and_shards fails (apt install libopenmpi-dev)")
endif()
add_test(NAME sweep_mpi_and_shards
  COMMAND /usr/bin/python3 ${VFSIM_SWEEP_TESTS} $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/scratch_mpi -k mpi,shards)
set_tests_properties(sweep_mpi_and_shards PROPERTIES LABELS "sweep;mpi" TIMEOUT 600)
