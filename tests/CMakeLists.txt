find_package(GTest REQUIRED)
include(GoogleTest)

# Test data (rule sets, configs) is read from the source tree.
add_compile_definitions(FS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include_directories(${PROJECT_SOURCE_DIR}/tests)  # support/: helpers shared by the suites

add_subdirectory(brain)
add_subdirectory(simplesoccer)
add_subdirectory(skills)
add_subdirectory(trainer)
add_subdirectory(robocup)
add_subdirectory(profile)
add_subdirectory(view)
add_subdirectory(distributed)
add_subdirectory(team)
add_subdirectory(release)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/rcss/CMakeLists.txt)
  add_subdirectory(rcss)
endif()

if(FS_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Dependencies point one way (tools/check-layers holds the allowed includes of every folder).
add_test(NAME layers COMMAND ${PROJECT_SOURCE_DIR}/tools/check-layers)
