# brain: the fuzzy rule language, membership functions and Mamdani inference (pure, no I/O on the hot path).
add_library(brain
  brain/vocabulary.cpp
  brain/rule_text.cpp
  brain/membership.cpp
  brain/skillset.cpp
  brain/engine.cpp
  brain/fll.cpp
  brain/config_reader.cpp)
target_include_directories(brain PUBLIC ${PROJECT_SOURCE_DIR}/agent)
target_link_libraries(brain PUBLIC yaml-cpp)
fs_embed_text(brain membership_simplesoccer ${PROJECT_SOURCE_DIR}/rulesets/membership/simplesoccer.yaml)
fs_embed_text(brain membership_robocup ${PROJECT_SOURCE_DIR}/rulesets/membership/robocup.yaml)

# skills: the mid-level skills and hunt actions (thesis Tables 2 and 3) over a small body interface.
add_library(skills skills/player.cpp)
target_include_directories(skills PUBLIC ${PROJECT_SOURCE_DIR}/agent)
target_link_libraries(skills PUBLIC brain)
