file(GLOB VGAS_COMPARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vgas_compare STATIC ${VGAS_COMPARE_SOURCES})
target_link_libraries(vgas_compare PUBLIC vgas_particles vgas_dsmc vgas_hydro vgas_core PRIVATE vgas_warnings)
