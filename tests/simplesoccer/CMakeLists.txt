find_package(ZLIB REQUIRED)  # decodes the HTML viewer's screenshot in test_html.cpp

add_executable(test_simplesoccer
  test_support.cpp
  test_world.cpp
  test_vision.cpp
  test_rules.cpp
  test_config.cpp
  test_replay.cpp
  test_html.cpp)
target_link_libraries(test_simplesoccer PRIVATE simplesoccer ZLIB::ZLIB GTest::gtest_main)
gtest_discover_tests(test_simplesoccer TEST_PREFIX "simplesoccer.")

# Replaces the global operator new to count allocations, so it is a binary of its own.
add_executable(test_simplesoccer_allocation test_allocation.cpp ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp)
target_include_directories(test_simplesoccer_allocation PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_simplesoccer_allocation PRIVATE simplesoccer GTest::gtest_main)
gtest_discover_tests(test_simplesoccer_allocation TEST_PREFIX "simplesoccer.")
