# cli: the command-line convention of every binary (--version, exit statuses, log format, data lookup).
file(RELATIVE_PATH bin_to_data /usr/${CMAKE_INSTALL_BINDIR} /usr/${FS_DATA_DIR})
configure_file(${PROJECT_SOURCE_DIR}/tools/cmake/release_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/release_info.cpp @ONLY)

# The commit is read at every build (not only at configure), so a binary never names an old one.
set(commit_cpp ${CMAKE_CURRENT_BINARY_DIR}/release_commit.cpp)
add_custom_target(release_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUT=${commit_cpp} -P ${PROJECT_SOURCE_DIR}/tools/cmake/commit.cmake
  BYPRODUCTS ${commit_cpp}
  COMMENT "Reading the git commit")

add_library(cli cli.cpp progress.cpp ${CMAKE_CURRENT_BINARY_DIR}/release_info.cpp ${commit_cpp})
add_dependencies(cli release_commit)
target_include_directories(cli PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(cli PUBLIC CLI11::CLI11 spdlog::spdlog)
