# The wire format everywhere; the MPI runs (mpirun -n 3 over the trainer binary) where the
# trainer was built with Open MPI: without it they skip, and fail under CI=true.
add_executable(test_distributed test_wire.cpp test_mpi.cpp)
target_link_libraries(test_distributed PRIVATE run GTest::gtest_main)
add_dependencies(test_distributed trainer)
if(MPI_CXX_FOUND)
  set(fs_mpiexec ${MPIEXEC_EXECUTABLE})
endif()
target_compile_definitions(test_distributed PRIVATE FS_TRAINER_BINARY="$<TARGET_FILE:trainer>"
                                                    FS_MPIEXEC="${fs_mpiexec}")
gtest_discover_tests(test_distributed TEST_PREFIX distributed. DISCOVERY_TIMEOUT 30)
