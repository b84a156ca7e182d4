file(GLOB VGAS_DSMC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vgas_dsmc STATIC ${VGAS_DSMC_SOURCES})
# The stepping, the collider and the near-wall streaming alone.
vgas_unity_batches(vgas_dsmc vibrated_box.cpp periodic_box.cpp wall_streaming.cpp)
target_link_libraries(vgas_dsmc PUBLIC vgas_core PRIVATE vgas_warnings)
