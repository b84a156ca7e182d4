file(GLOB VGAS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/lammps/*.cpp)
add_library(vgas_bench STATIC ${VGAS_BENCH_SOURCES})
target_link_libraries(vgas_bench PUBLIC vgas_compare PRIVATE vgas_warnings)
