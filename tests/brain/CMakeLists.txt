add_executable(test_brain
  test_rule_text.cpp
  test_membership.cpp
  test_skillset.cpp
  test_engine.cpp
  test_fuzzylite.cpp
  test_decision_memo.cpp
  test_text_files.cpp)
target_link_libraries(test_brain PRIVATE brain ga GTest::gtest_main)
gtest_discover_tests(test_brain)

# Replaces the global operator new to count allocations, so it is a binary of its own.
add_executable(test_brain_allocation test_allocation.cpp ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp)
target_include_directories(test_brain_allocation PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_brain_allocation PRIVATE brain ga GTest::gtest_main)
gtest_discover_tests(test_brain_allocation)
