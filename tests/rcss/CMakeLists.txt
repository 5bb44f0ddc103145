add_executable(test_rcss test_protocol.cpp test_say.cpp test_localise.cpp test_session.cpp test_udp.cpp test_server.cpp test_live.cpp)
target_link_libraries(test_rcss PRIVATE rcss rcss_server GTest::gtest_main)
# The live tests (test_live.cpp) start the agent binary; they run only when RCSSSERVER is set.
add_dependencies(test_rcss agent)
target_compile_definitions(test_rcss PRIVATE FS_AGENT_BINARY="$<TARGET_FILE:agent>")
gtest_discover_tests(test_rcss TEST_PREFIX rcss. DISCOVERY_TIMEOUT 30)
