add_executable(test_trainer test_chromosome.cpp test_fitness_selection.cpp test_evolve.cpp test_landscape.cpp
  test_parallel.cpp test_run_folder.cpp test_words.cpp test_early_end.cpp test_opposed_game.cpp)
target_link_libraries(test_trainer PRIVATE run GTest::gtest_main)
# The interrupt test runs the trainer as a user does, to send it Ctrl-C.
add_dependencies(test_trainer trainer)
target_compile_definitions(test_trainer PRIVATE FS_TRAINER_BINARY="$<TARGET_FILE:trainer>")
gtest_discover_tests(test_trainer TEST_PREFIX trainer.)
