# brain: the fuzzy rule language, membership functions and Mamdani inference (pure, no I/O on the hot path).
add_library(brain
  brain/vocabulary.cpp
  brain/decision_memo.cpp
  brain/rule_text.cpp
  brain/membership.cpp
  brain/skillset.cpp
  brain/engine.cpp
  brain/fll.cpp
  brain/config_reader.cpp
  brain/text_io.cpp)
target_include_directories(brain PUBLIC ${PROJECT_SOURCE_DIR}/agent)
target_link_libraries(brain PUBLIC yaml-cpp)
fs_embed_text(brain membership_simplesoccer ${PROJECT_SOURCE_DIR}/rulesets/membership/simplesoccer.yaml)
fs_embed_text(brain membership_robocup ${PROJECT_SOURCE_DIR}/rulesets/membership/robocup.yaml)

# skills: the mid-level skills and hunt actions (thesis Tables 2 and 3) over a small body interface.
add_library(skills skills/player.cpp)
target_include_directories(skills PUBLIC ${PROJECT_SOURCE_DIR}/agent)
target_link_libraries(skills PUBLIC brain)

# profile: the player a rule set was evolved as (and the SimpleSoccer it was evolved in), and the
# rule file that carries it.
add_library(profile profile/profile.cpp profile/rule_file.cpp)
target_include_directories(profile PUBLIC ${PROJECT_SOURCE_DIR}/agent)
target_link_libraries(profile PUBLIC skills simplesoccer)

# rcss: the rcssserver client: s-expression reader, message decoders, command encoders, what
# teammates say (librcsc's format), world model and localisation (Eigen), the player session
# and the UDP connection (Boost.Asio).
find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(rcss_protocol rcss/sexp.cpp rcss/landmarks.cpp rcss/messages.cpp rcss/commands.cpp rcss/say.cpp)
target_include_directories(rcss_protocol PUBLIC ${PROJECT_SOURCE_DIR}/agent)
add_library(rcss rcss/localise.cpp rcss/world.cpp rcss/session.cpp rcss/connection.cpp rcss/client.cpp rcss/coach.cpp rcss/interrupt.cpp)
target_link_libraries(rcss PUBLIC rcss_protocol skills Boost::headers Eigen3::Eigen spdlog::spdlog Threads::Threads)

# rcss_server: rcssserver processes of our own (the trainer's pitches, the live tests).
add_library(rcss_server rcss/server.cpp rcss/isolation.cpp)
target_include_directories(rcss_server PUBLIC ${PROJECT_SOURCE_DIR}/agent)
target_link_libraries(rcss_server PUBLIC Boost::headers)

# team: the formation and the roles of a team player beside its rule set.
add_library(team team/formation.cpp team/situation.cpp team/actions.cpp team/planner.cpp team/set_plays.cpp
  team/roles/keeper.cpp team/roles/on_ball.cpp team/roles/back.cpp team/roles/forward.cpp team/support.cpp team/tactics.cpp)
target_link_libraries(team PUBLIC rcss)
fs_embed_text(team formation_442 ${PROJECT_SOURCE_DIR}/server-configs/formation-442.yaml)

add_executable(agent agent_main.cpp)
target_link_libraries(agent PRIVATE rcss team profile cli)

# libFuzzer targets (FS_FUZZ, clang only): the server message reader and the rule file reader.
fs_fuzz_target(fuzz_rcss rcss/fuzz/fuzz_decode.cpp rcss_protocol)
fs_fuzz_target(fuzz_rules profile/fuzz/fuzz_rules.cpp profile)
