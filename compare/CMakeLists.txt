file(GLOB VGAS_COMPARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vgas_compare STATIC ${VGAS_COMPARE_SOURCES})
# Unity batches of 8 files: the headers each file parses (fmt, nlohmann/json, the levels' APIs) once per batch.
set_target_properties(vgas_compare PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
target_link_libraries(vgas_compare PUBLIC vgas_particles vgas_dsmc vgas_hydro vgas_core PRIVATE vgas_warnings)
if(MPI_C_FOUND)
  # Only compare/scan_mpi.cpp includes <mpi.h>.
  target_compile_definitions(vgas_compare PRIVATE VGAS_HAVE_MPI)
  target_link_libraries(vgas_compare PRIVATE MPI::MPI_C)
endif()
