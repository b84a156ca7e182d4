# Run at every build (cmake -P, from app/CMakeLists.txt): writes the header `vgas --version` prints,
# with the git commit of the source tree at build time. configure_file rewrites it only when its
# text changes, so an unchanged commit recompiles nothing.
execute_process(COMMAND git -C "${SOURCE_DIR}" rev-parse HEAD OUTPUT_VARIABLE VGAS_GIT_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR VGAS_GIT_COMMIT STREQUAL "")
  set(VGAS_GIT_COMMIT "unknown")
  set(VGAS_GIT_DIRTY "")
else()
  execute_process(COMMAND git -C "${SOURCE_DIR}" status --porcelain --untracked-files=no OUTPUT_VARIABLE changes
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(changes STREQUAL "")
    set(VGAS_GIT_DIRTY "")
  else()
    set(VGAS_GIT_DIRTY " (with uncommitted changes)")
  endif()
endif()
configure_file("${SOURCE_DIR}/app/build_info.hpp.in" "${OUTPUT}" @ONLY)
