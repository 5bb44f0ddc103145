# The release: what `cmake --install` puts where a Debian user expects it, the tournament team
# folder (`--target team-folder`) and the .deb (`--target package`, CPack).
install(TARGETS agent trainer simplesoccer_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The shipped data keeps the source tree's relative layout, so experiments' relative paths
# (simulator: ../../../simplesoccer/config/...) resolve the same installed as in a clone.
install(DIRECTORY rulesets server-configs DESTINATION ${FS_DATA_DIR})
install(DIRECTORY trainer/configs DESTINATION ${FS_DATA_DIR}/trainer)
install(DIRECTORY simplesoccer/config DESTINATION ${FS_DATA_DIR}/simplesoccer FILES_MATCHING PATTERN "*.yaml")

# The team as tournaments run it: start.sh, kill.sh, the rule set and the formation.
set(team_files ${PROJECT_SOURCE_DIR}/tools/team/start.sh ${PROJECT_SOURCE_DIR}/tools/team/kill.sh)
install(PROGRAMS ${team_files} DESTINATION ${FS_DATA_DIR}/team)
install(FILES rulesets/table5-champion.rules DESTINATION ${FS_DATA_DIR}/team RENAME team.rules)
install(FILES server-configs/formation-442.yaml DESTINATION ${FS_DATA_DIR}/team RENAME formation.yaml)

install(FILES README.md CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} RENAME copyright)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} OPTIONAL)

# A standalone team folder with its own copy of the agent (tournament machines copy folders).
set(team_dir ${CMAKE_BINARY_DIR}/team/fuzzy-soccer)
add_custom_target(team-folder ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${team_dir}
  COMMAND ${CMAKE_COMMAND} -E copy ${team_files} $<TARGET_FILE:agent> ${team_dir}
  COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/rulesets/table5-champion.rules ${team_dir}/team.rules
  COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/server-configs/formation-442.yaml ${team_dir}/formation.yaml
  DEPENDS agent
  COMMENT "Making the team folder ${team_dir}")

set(CPACK_PACKAGE_NAME fuzzy-soccer)
set(CPACK_PACKAGE_VENDOR "fuzzy-soccer")
set(CPACK_PACKAGE_CONTACT "fuzzy-soccer developers <fuzzy-soccer@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Fuzzy rule-based soccer players evolved by a messy GA in SimpleSoccer and on rcssserver")
set(CPACK_PACKAGE_DESCRIPTION
    "The trainer evolves fuzzy rule sets in SimpleSoccer, an embedded fast simulator, and refines them\n against rcssserver; the agent plays them on any rcssserver, alone or as a team of eleven.")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends from the libraries the binaries link
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "openmpi-bin, chromium")
include(CPack)
