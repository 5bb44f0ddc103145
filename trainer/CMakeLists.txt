# ga: the messy-coded genetic algorithm's representation and operators (thesis 2.2.5, 4.5, 7.3).
add_library(ga ga/chromosome.cpp ga/operators.cpp ga/selection.cpp ga/evolution.cpp)
target_include_directories(ga PUBLIC ${PROJECT_SOURCE_DIR}/trainer)
target_link_libraries(ga PUBLIC brain)

# evaluation: fitness functions and the evaluators the GA calls (SimpleSoccer on every core).
add_library(evaluation evaluation/fitness.cpp evaluation/simplesoccer_evaluator.cpp)
target_include_directories(evaluation PUBLIC ${PROJECT_SOURCE_DIR}/trainer)
target_link_libraries(evaluation PUBLIC ga skills simplesoccer Threads::Threads)

# landscape: random walks over the fitness landscape and their measures (thesis 2.4, chapter 7).
add_library(landscape landscape/measures.cpp landscape/walk.cpp)
target_include_directories(landscape PUBLIC ${PROJECT_SOURCE_DIR}/trainer)
target_link_libraries(landscape PUBLIC evaluation)

# robocup: evaluation on rcssserver processes of our own (thesis chapter 5): server processes,
# pitches (trainer and player in one thread) and the evaluator pool.
add_library(robocup robocup/server.cpp robocup/pitch.cpp robocup/evaluator.cpp)
target_include_directories(robocup PUBLIC ${PROJECT_SOURCE_DIR}/trainer)
target_link_libraries(robocup PUBLIC evaluation rcss)
fs_embed_text(robocup training_options ${PROJECT_SOURCE_DIR}/server-configs/training.options)

# run: experiments, run folders (checkpoints, CSV, plots) and the play command.
add_library(run run/experiment.cpp run/evolve.cpp run/files.cpp run/plot.cpp run/play.cpp run/walk.cpp run/series.cpp run/seeding.cpp run/interrupt.cpp run/correlate.cpp)
target_include_directories(run PUBLIC ${PROJECT_SOURCE_DIR}/trainer)
target_link_libraries(run PUBLIC evaluation landscape robocup)

add_executable(trainer main.cpp rules_command.cpp)
target_link_libraries(trainer PRIVATE run CLI11::CLI11)
