add_executable(test_team test_team.cpp test_team_live.cpp test_matches_live.cpp test_mixed_live.cpp)
target_link_libraries(test_team PRIVATE team view rcss_server GTest::gtest_main)
# The live tests start the agent binary (and tools/matches the trainer, for the summaries);
# they run only when RCSSSERVER is set (the mixed teams' also need HELIOS, helios-base's folder).
add_dependencies(test_team agent trainer)
target_compile_definitions(test_team PRIVATE FS_AGENT_BINARY="$<TARGET_FILE:agent>"
                                             FS_TRAINER_BINARY="$<TARGET_FILE:trainer>")
gtest_discover_tests(test_team TEST_PREFIX team. DISCOVERY_TIMEOUT 30)
