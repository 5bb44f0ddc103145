# ga: the messy-coded genetic algorithm's representation and operators (thesis 2.2.5, 4.5, 7.3).
add_library(ga ga/chromosome.cpp)
target_include_directories(ga PUBLIC ${PROJECT_SOURCE_DIR}/trainer)
target_link_libraries(ga PUBLIC brain)

add_executable(trainer main.cpp rules_command.cpp)
target_link_libraries(trainer PRIVATE brain ga CLI11::CLI11)
