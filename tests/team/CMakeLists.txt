add_executable(test_team test_team.cpp test_team_live.cpp)
target_link_libraries(test_team PRIVATE team view rcss_server GTest::gtest_main)
# The live test starts the agent binary; it runs only when RCSSSERVER is set.
add_dependencies(test_team agent)
target_compile_definitions(test_team PRIVATE FS_AGENT_BINARY="$<TARGET_FILE:agent>")
gtest_discover_tests(test_team TEST_PREFIX team. DISCOVERY_TIMEOUT 30)
