# The trainer's parts, lowest first; each folder is one library, and dependencies point one way:
# ga <- evaluation <- {simplesoccer_evaluation <- landscape, robocup} <- experiment <- {run_folder, distributed}
# <- run.

# parallel: the one parallel loop (worker threads claiming items in turn).
add_library(parallel INTERFACE)
target_include_directories(parallel INTERFACE ${PROJECT_SOURCE_DIR}/trainer)
target_link_libraries(parallel INTERFACE Threads::Threads)

# ga: the messy-coded genetic algorithm's representation and operators (thesis 2.2.5, 4.5, 7.3).
add_library(ga ga/chromosome.cpp ga/operators.cpp ga/selection.cpp ga/evolution.cpp)
target_include_directories(ga PUBLIC ${PROJECT_SOURCE_DIR}/trainer)
target_link_libraries(ga PUBLIC brain)
fs_fuzz_target(fuzz_checkpoint ga/fuzz/fuzz_checkpoint.cpp ga)

# evaluation: what every evaluator shares: fitness functions, the mean over games, game seeds,
# the player setup.
add_library(evaluation evaluation/fitness.cpp evaluation/opposition.cpp)
target_link_libraries(evaluation PUBLIC ga skills)

# simplesoccer_evaluation: the SimpleSoccer evaluator, on every core.
add_library(simplesoccer_evaluation evaluation/simplesoccer_evaluator.cpp evaluation/opposed_game.cpp
                                    evaluation/early_end.cpp)
target_link_libraries(simplesoccer_evaluation PUBLIC evaluation simplesoccer parallel)

# landscape: random walks over the fitness landscape, their measures and statistics (thesis 2.4,
# chapter 7; the rank correlation of 4.7.3).
add_library(landscape landscape/measures.cpp landscape/statistics.cpp landscape/walk.cpp)
target_link_libraries(landscape PUBLIC simplesoccer_evaluation)

# robocup: evaluation on rcssserver processes of our own (thesis chapter 5): pitches (trainer
# and player in one thread, helios-base's opponents beside them) and the evaluator pool. Knows nothing of SimpleSoccer.
add_library(robocup robocup/opponents.cpp robocup/pitch.cpp robocup/evaluator.cpp robocup/calibration.cpp)
target_link_libraries(robocup PUBLIC evaluation rcss rcss_server parallel)

# experiment: experiment files (YAML) resolved into every setting of a run, and back.
add_library(experiment experiment/experiment.cpp)
target_link_libraries(experiment PUBLIC simplesoccer_evaluation landscape robocup profile)
fs_embed_text(experiment training_options ${PROJECT_SOURCE_DIR}/server-configs/training.options)
fs_fuzz_target(fuzz_experiment experiment/fuzz/fuzz_experiment.cpp experiment)

# run_folder: the run folder's files (tables, rule files, atomic writes, seeds), written and read.
add_library(run_folder run_folder/files.cpp run_folder/run_folder.cpp run_folder/seeding.cpp)
target_link_libraries(run_folder PUBLIC ga robocup profile)

# plot: line charts and fitness ring graphs as SVG.
add_library(plot plot/plot.cpp)
target_include_directories(plot PUBLIC ${PROJECT_SOURCE_DIR}/trainer)
target_link_libraries(plot PUBLIC brain)

# view: rcssserver game logs (.rcg, and .rcg.gz through zlib) and the page that plays them back in a
# browser.
find_package(ZLIB REQUIRED)
add_library(view view/rcg.cpp view/page.cpp view/match.cpp view/series.cpp view/passes.cpp)
target_link_libraries(view PUBLIC run_folder rcss_protocol simplesoccer PRIVATE ZLIB::ZLIB)
fs_fuzz_target(fuzz_rcg view/fuzz/fuzz_rcg.cpp view)

# distributed: evaluation farmed out over the ranks of an Open MPI job (rank 0 runs the command,
# every rank evaluates). Without MPI (FS_MPI=OFF, or not found) every job is one process.
add_library(distributed distributed/job.cpp distributed/wire.cpp distributed/farm.cpp)
target_link_libraries(distributed PUBLIC experiment)
if(MPI_CXX_FOUND)
  target_link_libraries(distributed PRIVATE MPI::MPI_CXX)
  target_compile_definitions(distributed PRIVATE FS_HAVE_MPI=1)
  # The one-process job (a build without MPI) is compiled too, so that its path cannot rot.
  add_library(distributed_without_mpi OBJECT distributed/job.cpp)
  target_link_libraries(distributed_without_mpi PRIVATE experiment)
endif()

# run: the trainer's commands.
add_library(run run/evolve.cpp run/play.cpp run/walk.cpp run/series.cpp run/correlate.cpp run/calibrate.cpp run/compare.cpp run/rules.cpp run/view.cpp)
target_link_libraries(run PUBLIC experiment run_folder plot view distributed cli)

add_executable(trainer main.cpp)
target_link_libraries(trainer PRIVATE run cli)
