# Benchmarks: built with the project, never run by ctest (speed is measured, not asserted).
find_package(benchmark REQUIRED)

add_executable(bench_brain bench_brain.cpp)
target_link_libraries(bench_brain PRIVATE brain ga benchmark::benchmark)

add_executable(bench_trainer bench_trainer.cpp)
target_link_libraries(bench_trainer PRIVATE run benchmark::benchmark)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_simplesoccer.cpp)
  add_executable(bench_simplesoccer bench_simplesoccer.cpp)
  target_link_libraries(bench_simplesoccer PRIVATE simplesoccer benchmark::benchmark)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_rcss.cpp)
  add_executable(bench_rcss bench_rcss.cpp)
  target_link_libraries(bench_rcss PRIVATE rcss team benchmark::benchmark)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_robocup.cpp)
  add_executable(bench_robocup bench_robocup.cpp)
  target_link_libraries(bench_robocup PRIVATE robocup benchmark::benchmark)
endif()
