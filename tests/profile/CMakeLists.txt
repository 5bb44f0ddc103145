add_executable(test_profile test_profile.cpp test_playback.cpp)
target_link_libraries(test_profile PRIVATE run GTest::gtest_main)
# The playback tests start the agent and trainer binaries.
add_dependencies(test_profile agent trainer)
target_compile_definitions(test_profile PRIVATE FS_AGENT_BINARY="$<TARGET_FILE:agent>"
                                                FS_TRAINER_BINARY="$<TARGET_FILE:trainer>")
gtest_discover_tests(test_profile TEST_PREFIX profile. DISCOVERY_TIMEOUT 30)
