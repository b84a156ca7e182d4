file(GLOB VGAS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vgas ${VGAS_APP_SOURCES})
target_link_libraries(vgas PRIVATE vgas_bench vgas_compare CLI11::CLI11 vgas_warnings)

# `vgas --version`: the commit is read at every build, not only at configure time.
set(VGAS_BUILD_INFO ${PROJECT_BINARY_DIR}/generated/app/build_info.hpp)
add_custom_target(vgas_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${VGAS_BUILD_INFO}
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${VGAS_BUILD_INFO}
  COMMENT "" VERBATIM)
add_dependencies(vgas vgas_build_info)
target_include_directories(vgas PRIVATE ${PROJECT_BINARY_DIR}/generated/app)

# `cmake --install`: the CLI into bin/ (the Python module installs itself: python/CMakeLists.txt).
install(TARGETS vgas RUNTIME DESTINATION bin)
