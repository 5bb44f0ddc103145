add_executable(test_skills test_player.cpp test_shot.cpp)
target_link_libraries(test_skills PRIVATE skills GTest::gtest_main)
gtest_discover_tests(test_skills TEST_PREFIX skills.)
