# simplesoccer: the embedded grid simulator (thesis chapter 3). Depends on nothing of ours.
add_library(simplesoccer
  config.cpp
  game.cpp
  scripted.cpp
  opponents.cpp
  replay.cpp
  text_file.cpp
  render.cpp)
# Users include "simplesoccer/..."; the include root holds only a link to this folder, so no
# header of another part is reachable from here.
set(include_root ${CMAKE_CURRENT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${include_root})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${include_root}/simplesoccer SYMBOLIC)
target_include_directories(simplesoccer PUBLIC ${include_root})
target_link_libraries(simplesoccer PUBLIC yaml-cpp)
fs_embed_text(simplesoccer simplesoccer_default_config ${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml)

add_executable(simplesoccer_cli main.cpp)
set_target_properties(simplesoccer_cli PROPERTIES OUTPUT_NAME simplesoccer)
target_link_libraries(simplesoccer_cli PRIVATE simplesoccer cli)
