add_executable(test_robocup test_robocup.cpp test_agent_playback.cpp test_game_logs.cpp test_calibration.cpp
                            test_opponents.cpp)
target_link_libraries(test_robocup PRIVATE run GTest::gtest_main)
# The live tests run only when RCSSSERVER names an rcssserver binary; they start the trainer
# and the agent.
add_dependencies(test_robocup trainer agent)
target_compile_definitions(test_robocup PRIVATE FS_TRAINER_BINARY="$<TARGET_FILE:trainer>"
                                                FS_AGENT_BINARY="$<TARGET_FILE:agent>")
gtest_discover_tests(test_robocup TEST_PREFIX robocup. DISCOVERY_TIMEOUT 30)
