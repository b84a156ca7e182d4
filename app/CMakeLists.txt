file(GLOB VGAS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vgas ${VGAS_APP_SOURCES})
target_link_libraries(vgas PRIVATE vgas_bench vgas_compare CLI11::CLI11 vgas_warnings)
