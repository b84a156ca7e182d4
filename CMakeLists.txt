cmake_minimum_required(VERSION 3.20)
project(vgas VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O3 -g -DNDEBUG")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# AddressSanitizer + UndefinedBehaviorSanitizer for the whole build (issue 14), e.g.
#   cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVGAS_SANITIZE=ON
option(VGAS_SANITIZE "build with -fsanitize=address,undefined" OFF)
if(VGAS_SANITIZE)
  # -O1, as the sanitizers' documentation advises: readable stacks, and the build in half the time.
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g -DNDEBUG")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer targets for the scene loader and the --set parser (fuzz/, `make fuzz`), clang only:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DVGAS_FUZZ=ON -DBUILD_TESTING=OFF
# Everything is compiled with the fuzzer's coverage and ASan + UBSan; the normal build is untouched.
option(VGAS_FUZZ "build the libFuzzer targets in fuzz/ (clang)" OFF)
if(VGAS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VGAS_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The particle engine's neighbour-list variants (docs/particles.md, "Neighbour structures"): measured
# slower than the cells in every scene, so `[particles] neighbours = "auto"` never picks them; they
# double the engine's instantiations, so they are built only on request:
#   cmake -S . -B build-lists -DVGAS_NEIGHBOUR_LISTS=ON
# Without them a scene asking for "lists" is refused naming the key and this option.
option(VGAS_NEIGHBOUR_LISTS "build the particle engine's neighbour-list variants ([particles] neighbours = \"lists\")" OFF)

find_package(SUNDIALS REQUIRED COMPONENTS cvodes ida kinsol)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# Scans over MPI ranks (issue 16, docs/cluster.md) when Open MPI is found; without it scans use
# threads only. -DVGAS_MPI=OFF builds without MPI even where it is installed.
option(VGAS_MPI "spread scans over MPI ranks when MPI is found" ON)
if(VGAS_MPI)
  find_package(MPI COMPONENTS C)
endif()
if(MPI_C_FOUND)
  message(STATUS "vgas: MPI ${MPI_C_VERSION} found; mpirun: ${MPIEXEC_EXECUTABLE}")
else()
  message(STATUS "vgas: building without MPI (scans use threads only)")
endif()

include(cmake/python.cmake)

# Our own warnings only; system headers are included with -isystem by the imported targets.
add_library(vgas_warnings INTERFACE)
target_compile_options(vgas_warnings INTERFACE -Wall -Wextra -Wpedantic)

# Build time (docs/architecture.md, "Build time"): each library compiles in unity batches of 8 files,
# which parse their shared headers once. The files that hold a level's hot loop compile alone, so that
# their code generation (inlining, hence speed) is the one each level was benchmarked with.
function(vgas_unity_batches target)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  foreach(f ${ARGN})
    set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/${f} TARGET_DIRECTORY ${target}
                                PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endforeach()
endfunction()

add_subdirectory(core)
add_subdirectory(particles)
add_subdirectory(dsmc)
add_subdirectory(hydro)
add_subdirectory(compare)
add_subdirectory(bench)
add_subdirectory(app)
if(VGAS_FUZZ)
  add_subdirectory(fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
endif()
# After CTest: the module's pytest suite is registered with the C++ tests (`make test` runs it).
if(VGAS_PYTHON_BUILT)
  add_subdirectory(python)
endif()
