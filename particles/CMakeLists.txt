file(GLOB VGAS_PARTICLES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vgas_particles STATIC ${VGAS_PARTICLES_SOURCES})
target_link_libraries(vgas_particles PUBLIC vgas_core PRIVATE vgas_warnings)
