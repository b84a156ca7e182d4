file(GLOB VGAS_HYDRO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vgas_hydro STATIC ${VGAS_HYDRO_SOURCES})
# The right-hand sides the integrators and Newton call alone.
vgas_unity_batches(vgas_hydro cycle_integrator.cpp cycle_model.cpp hydro_model.cpp constitutive.cpp)
target_link_libraries(vgas_hydro PUBLIC vgas_core
  PRIVATE vgas_warnings SUNDIALS::kinsol_shared SUNDIALS::cvodes_shared SUNDIALS::ida_shared
          SUNDIALS::nvecserial_shared SUNDIALS::sunlinsolband_shared SUNDIALS::sunmatrixband_shared)
