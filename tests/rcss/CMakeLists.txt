add_executable(test_rcss test_protocol.cpp test_localise.cpp test_session.cpp test_udp.cpp)
target_link_libraries(test_rcss PRIVATE rcss GTest::gtest_main)
gtest_discover_tests(test_rcss TEST_PREFIX rcss. DISCOVERY_TIMEOUT 30)
