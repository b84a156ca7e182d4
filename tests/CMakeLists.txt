# One test executable per (kind, level): tests/<kind>/<level>_*.cpp -> test_<kind>_<level>,
# linked against vgas_<level> (so a level's tests build without the others).
include(Catch)

# Build time (a fresh clone's `make test` builds ~110 test files): the test code is compiled at -O1
# (what runs long is the levels' code, compiled as the build type says; -O1 halves the files' code
# generation), with one precompiled header of the third-party headers most tests include, built once
# and reused by every test executable. A test file that instantiates a level's hot loop itself (a
# test-only law or wall through the engine's templates) keeps the build type's optimisation
# (VGAS_TEST_HOT_FILES) and parses its headers.
# gcc 12 at -O1 warns of std::string copies out of bounds that are not (-Warray-bounds false
# positives, gcc bug 105329), and of a string's memcpy overflowing (-Wstringop-overflow, the same
# family): off for the test files only.
set(VGAS_TEST_OPT -O1 -Wno-array-bounds -Wno-stringop-overflow)
if(VGAS_SANITIZE OR CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(VGAS_TEST_OPT "")
endif()
# Catch2's own runner (its whole implementation, CATCH_CONFIG_MAIN) too: 17 s of CPU at -O3.
add_library(vgas_catch_main OBJECT catch_main.cpp)
target_link_libraries(vgas_catch_main PUBLIC Catch2::Catch2)
target_compile_options(vgas_catch_main PRIVATE ${VGAS_TEST_OPT})
set(VGAS_TEST_HOT_FILES levels/levels_third_law.cpp physics/dsmc_barometric.cpp unit/dsmc_collision_rate.cpp
    unit/dsmc_parts.cpp unit/dsmc_run_control.cpp unit/dsmc_walls.cpp unit/particles_machinery.cpp)
list(TRANSFORM VGAS_TEST_HOT_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
# An executable, so that it compiles with the test executables' flags (-fPIE): gcc ignores a
# precompiled header built with other code-generation settings.
add_executable(vgas_test_pch support/precompiled_main.cpp)
target_link_libraries(vgas_test_pch PRIVATE vgas_core Catch2::Catch2 vgas_warnings)  # -Wpedantic changes the predefined macros
target_compile_options(vgas_test_pch PRIVATE ${VGAS_TEST_OPT})
target_precompile_headers(vgas_test_pch PRIVATE <catch2/catch.hpp> <nlohmann/json.hpp> <fmt/format.h>
                          <toml++/toml.h> <filesystem> <map> <string> <vector>)

# Labels: `slow` for the tests Catch tags [slow], `fast` for the others, so `ctest -L fast` runs the
# fast tests (`make test-asan`); the kind is the name's prefix (`ctest -R '^unit\.'`). A group with
# [slow] tests is registered twice, once per side of the tag: names and count stay those of one
# registration. (One label each: catch_discover_tests splits a list-valued property.)
# Every registered test runs with `--warn NoTests`: a name ctest cannot pass through whole (a ';'
# splits it) then fails instead of passing with "No test cases matched".
# Test cases tagged [lists] need the neighbour-list engines (VGAS_NEIGHBOUR_LISTS): in a build
# without them they are registered DISABLED, so ctest lists each as "Not Run (Disabled)" in its
# summary ("The following tests did not run") instead of passing or vanishing.
function(vgas_discover_tests exe has_slow has_lists prefix spec)
  cmake_parse_arguments(V "" "" "EXTRA_ARGS" ${ARGN})
  set(args EXTRA_ARGS --warn NoTests ${V_EXTRA_ARGS})
  if(has_lists AND NOT VGAS_NEIGHBOUR_LISTS)
    catch_discover_tests(${exe} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TEST_PREFIX "${prefix}"
                         TEST_SPEC "${spec}[lists]" ${args} PROPERTIES DISABLED TRUE LABELS lists)
    set(spec "${spec}~[lists]")
  endif()
  if(has_slow)
    catch_discover_tests(${exe} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TEST_PREFIX "${prefix}"
                         TEST_SPEC "${spec}[slow]" ${args} PROPERTIES LABELS slow ${VGAS_TEST_ENV})
    set(spec "${spec}~[slow]")
  endif()
  if(spec STREQUAL "")
    catch_discover_tests(${exe} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TEST_PREFIX "${prefix}"
                         ${args} PROPERTIES LABELS fast ${VGAS_TEST_ENV})
  else()
    catch_discover_tests(${exe} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TEST_PREFIX "${prefix}"
                         TEST_SPEC "${spec}" ${args} PROPERTIES LABELS fast ${VGAS_TEST_ENV})
  endif()
endfunction()

# The hot files: the build type's optimisation, so no -O1 precompiled header (gcc refuses a header
# built at another level of optimisation).
if(VGAS_TEST_OPT)
  set_source_files_properties(${VGAS_TEST_HOT_FILES} PROPERTIES SKIP_PRECOMPILE_HEADERS ON COMPILE_OPTIONS -O3)
endif()
# Each executable compiles its files in unity batches of 8 (2.5x less CPU than one file each: the
# headers are parsed once per batch), so the names in a test file's anonymous namespace must differ
# from its neighbours' (the compiler says so if not). These files keep the paper's one-letter
# constants (m, d, layers) that their neighbours share, and compile alone.
set(VGAS_TEST_ALONE_FILES physics/hydro_cycle_exact.cpp physics/hydro_dilute.cpp unit/hydro_walls.cpp)
list(TRANSFORM VGAS_TEST_ALONE_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set_source_files_properties(${VGAS_TEST_HOT_FILES} ${VGAS_TEST_ALONE_FILES} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
foreach(kind unit physics levels hard cli)
  file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*.cpp)
  set(groups "")
  foreach(f ${files})
    get_filename_component(name ${f} NAME_WE)
    string(REGEX REPLACE "_.*" "" level ${name})
    list(APPEND groups ${level})
    list(APPEND files_${kind}_${level} ${f})
  endforeach()
  list(REMOVE_DUPLICATES groups)
  foreach(level ${groups})
    set(exe test_${kind}_${level})
    add_executable(${exe} ${files_${kind}_${level}} $<TARGET_OBJECTS:vgas_catch_main>)
    target_compile_options(${exe} PRIVATE ${VGAS_TEST_OPT})
    target_precompile_headers(${exe} REUSE_FROM vgas_test_pch)
    set_target_properties(${exe} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    if(TARGET vgas_${level})
      target_link_libraries(${exe} PRIVATE vgas_${level})
    else()
      target_link_libraries(${exe} PRIVATE vgas_compare)
    endif()
    target_link_libraries(${exe} PRIVATE Catch2::Catch2 vgas_warnings)
    target_compile_definitions(${exe} PRIVATE VGAS_EXE="$<TARGET_FILE:vgas>")
    if(kind STREQUAL "cli")
      add_dependencies(${exe} vgas)
      if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
        target_compile_definitions(${exe} PRIVATE VGAS_MPIEXEC="${MPIEXEC_EXECUTABLE}")
      endif()
    endif()
    set(has_slow FALSE)
    set(has_lists FALSE)
    foreach(f ${files_${kind}_${level}})
      file(STRINGS ${f} slow_tags REGEX "\\[slow\\]")
      if(slow_tags)
        set(has_slow TRUE)
      endif()
      file(STRINGS ${f} lists_tags REGEX "\\[lists\\]")
      if(lists_tags)
        set(has_lists TRUE)
      endif()
    endforeach()
    if(exe STREQUAL "test_physics_particles")
      # The particle physics on each neighbour structure (tests/physics/particles_support.hpp). The
      # extra (default) argument only tells Catch's two registrations apart.
      set(VGAS_TEST_ENV ENVIRONMENT "VGAS_TEST_NEIGHBOURS=cells")
      vgas_discover_tests(${exe} ${has_slow} ${has_lists} "${kind}.${level}: " "")
      # [cells-only]: the barometric equilibrium test, whose 6-seed check failed once on lists at 4.6
      # standard errors while 24 seeds show no difference between the structures (docs/particles.md,
      # "Neighbour structures"); on lists it takes 75 s, and auto never picks lists.
      set(VGAS_TEST_ENV ENVIRONMENT "VGAS_TEST_NEIGHBOURS=lists")
      if(VGAS_NEIGHBOUR_LISTS)
        vgas_discover_tests(${exe} ${has_slow} ${has_lists} "${kind}.${level}.lists: " "~[cells-only]" EXTRA_ARGS --order decl)
      else()
        # Without the list engines the whole set on lists is registered DISABLED (listed, not run).
        catch_discover_tests(${exe} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TEST_PREFIX "${kind}.${level}.lists: "
                             TEST_SPEC "~[cells-only]" PROPERTIES DISABLED TRUE LABELS lists)
      endif()
      unset(VGAS_TEST_ENV)
    else()
      vgas_discover_tests(${exe} ${has_slow} ${has_lists} "${kind}.${level}: " "")
    endif()
  endforeach()
endforeach()
