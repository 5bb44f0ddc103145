find_package(ZLIB REQUIRED)  # decodes the page's screenshot
add_executable(test_view test_view.cpp test_match.cpp test_series.cpp test_passes.cpp)
target_link_libraries(test_view PRIVATE view ZLIB::ZLIB GTest::gtest_main)
gtest_discover_tests(test_view TEST_PREFIX view.)
