# The release as a user meets it: the command-line convention of every binary, and the .deb.
add_executable(test_release test_cli.cpp)
target_link_libraries(test_release PRIVATE rcss_server GTest::gtest_main)
add_dependencies(test_release agent trainer simplesoccer_cli)
target_compile_definitions(test_release PRIVATE FS_AGENT_BINARY="$<TARGET_FILE:agent>"
                                                FS_TRAINER_BINARY="$<TARGET_FILE:trainer>"
                                                FS_SIMPLESOCCER_BINARY="$<TARGET_FILE:simplesoccer_cli>"
                                                FS_VERSION="${PROJECT_VERSION}")
gtest_discover_tests(test_release TEST_PREFIX release. DISCOVERY_TIMEOUT 30)

# CPack builds the .deb from this build folder; it is unpacked into a scratch root and run there.
add_test(NAME release.package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${PROJECT_BINARY_DIR})
set_tests_properties(release.package PROPERTIES TIMEOUT 900)

# Live: the team folder started by its start.sh against helios-base and stopped by its kill.sh.
add_test(NAME release.team_folder COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_team_folder.sh ${PROJECT_BINARY_DIR})
set_tests_properties(release.team_folder PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
