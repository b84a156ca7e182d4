file(GLOB VGAS_DSMC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vgas_dsmc STATIC ${VGAS_DSMC_SOURCES})
target_link_libraries(vgas_dsmc PUBLIC vgas_core PRIVATE vgas_warnings)
