add_executable(test_trainer test_chromosome.cpp test_fitness_selection.cpp test_evolve.cpp test_landscape.cpp
  test_parallel.cpp test_run_folder.cpp test_words.cpp test_early_end.cpp)
target_link_libraries(test_trainer PRIVATE run GTest::gtest_main)
gtest_discover_tests(test_trainer TEST_PREFIX trainer.)
