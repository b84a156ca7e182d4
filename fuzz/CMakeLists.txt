# libFuzzer targets for the scene loader and the --set parser (issue 14) and for whole command
# lines (issue 29; `make fuzz`, docs/sanitizers.md). Built only with -DVGAS_FUZZ=ON and clang.
foreach(target fuzz_scene_text fuzz_set_override)
  add_executable(${target} ${target}.cpp)
  # vgas_compare: the scenes are read with the registered levels' sections, as `vgas check` does
  target_link_libraries(${target} PRIVATE vgas_compare vgas_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The CLI itself (vgas_cli: app/ without its main) under --dry-run.
add_executable(fuzz_cli_argv fuzz_cli_argv.cpp)
target_link_libraries(fuzz_cli_argv PRIVATE vgas_cli vgas_warnings)
target_link_options(fuzz_cli_argv PRIVATE -fsanitize=fuzzer)
