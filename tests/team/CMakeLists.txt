add_executable(test_team test_team.cpp)
target_link_libraries(test_team PRIVATE team GTest::gtest_main)
gtest_discover_tests(test_team TEST_PREFIX team. DISCOVERY_TIMEOUT 30)
