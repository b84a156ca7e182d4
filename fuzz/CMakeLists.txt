# libFuzzer targets for the scene loader and the --set parser (issue 14) and for whole command
# lines (issue 29; `make fuzz`, docs/sanitizers.md). Built only with -DVGAS_FUZZ=ON and clang.
foreach(target fuzz_scene_text fuzz_set_override)
  add_executable(${target} ${target}.cpp)
  # vgas_compare: the scenes are read with the registered levels' sections, as `vgas check` does
  target_link_libraries(${target} PRIVATE vgas_compare vgas_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The CLI itself (app/main.cpp without its main) under --dry-run.
add_executable(fuzz_cli_argv fuzz_cli_argv.cpp ${PROJECT_SOURCE_DIR}/app/main.cpp)
target_compile_definitions(fuzz_cli_argv PRIVATE VGAS_NO_MAIN)
target_link_libraries(fuzz_cli_argv PRIVATE vgas_bench vgas_compare CLI11::CLI11 vgas_warnings)
add_dependencies(fuzz_cli_argv vgas_build_info)
target_include_directories(fuzz_cli_argv PRIVATE ${PROJECT_BINARY_DIR}/generated/app)
target_link_options(fuzz_cli_argv PRIVATE -fsanitize=fuzzer)
