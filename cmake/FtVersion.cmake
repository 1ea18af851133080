# Script mode (cmake -P), run by the ft_version target at every build: writes the version
# header with the commit the sources are at now, so a rebuild after a pull or a commit stamps
# outputs (dataset.json, leaderboard.json, checkpoints) with the right commit without a
# reconfigure. configure_file() leaves the header untouched when nothing changed, so nothing
# recompiles then.
#   -DFT_SOURCE_DIR=... -DFT_VERSION_IN=... -DFT_VERSION_OUT=... -DPROJECT_VERSION=...
execute_process(COMMAND git rev-parse HEAD
                WORKING_DIRECTORY ${FT_SOURCE_DIR}
                OUTPUT_VARIABLE FT_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE _ft_git_rc)
if(NOT _ft_git_rc EQUAL 0 OR FT_GIT_COMMIT STREQUAL "")
  set(FT_GIT_COMMIT "unknown")
endif()
configure_file(${FT_VERSION_IN} ${FT_VERSION_OUT} @ONLY)
