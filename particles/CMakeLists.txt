file(GLOB VGAS_PARTICLES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT VGAS_NEIGHBOUR_LISTS)
  # The neighbour-list engines (engine_*_lists.cpp) only with -DVGAS_NEIGHBOUR_LISTS=ON.
  list(FILTER VGAS_PARTICLES_SOURCES EXCLUDE REGEX "_lists\\.cpp$")
endif()
add_library(vgas_particles STATIC ${VGAS_PARTICLES_SOURCES})
# The engine's instantiations (one per flight x spin x neighbours) alone.
file(GLOB VGAS_ENGINE_INSTANTIATIONS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/engine_*.cpp)
vgas_unity_batches(vgas_particles ${VGAS_ENGINE_INSTANTIATIONS})
target_link_libraries(vgas_particles PUBLIC vgas_core PRIVATE vgas_warnings)
# Public: the tests and the benchmarks ask the build whether the lists exist (particles/neighbour_choice.hpp).
target_compile_definitions(vgas_particles PUBLIC VGAS_NEIGHBOUR_LISTS=$<BOOL:${VGAS_NEIGHBOUR_LISTS}>)
