# vgas_cli: the command line (app/cli.cpp) and its subcommands (app/commands/, one file each);
# the executable is app/main.cpp on it, and so is fuzz/fuzz_cli_argv.cpp.
file(GLOB VGAS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
list(REMOVE_ITEM VGAS_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(vgas_cli STATIC ${VGAS_CLI_SOURCES})
# Compiled as one translation unit: every file here includes CLI11 2.1, whose header alone costs
# about 5 s of CPU at -O3 (its validators are objects defined in every file that includes it);
# fourteen files compiled apart took 103 s against 13 s for the one main.cpp they came from.
set_target_properties(vgas_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 32)
target_link_libraries(vgas_cli PUBLIC vgas_bench vgas_compare CLI11::CLI11 PRIVATE vgas_warnings)

add_executable(vgas main.cpp)
target_link_libraries(vgas PRIVATE vgas_cli vgas_warnings)

# `vgas --version`: the commit is read at every build, not only at configure time; app/cli.cpp
# includes it as "app/build_info.hpp" (the generated folder is on vgas_core's include path).
set(VGAS_BUILD_INFO ${PROJECT_BINARY_DIR}/generated/app/build_info.hpp)
add_custom_target(vgas_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${VGAS_BUILD_INFO}
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${VGAS_BUILD_INFO}
  COMMENT "" VERBATIM)
add_dependencies(vgas_cli vgas_build_info)

# `cmake --install`: the CLI into bin/ (the Python module installs itself: python/CMakeLists.txt).
install(TARGETS vgas RUNTIME DESTINATION bin)
