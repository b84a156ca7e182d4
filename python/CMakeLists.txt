# The Python module (docs/python.md): the extension vgas._vgas (src/) and the package vgas/ around
# it, assembled in build/python/vgas so that `PYTHONPATH=build/python` imports it from the build
# tree; `cmake --install` puts the same folder into the interpreter's dist-packages (or
# site-packages) under the install prefix, -DVGAS_PYTHON_INSTALL_DIR=... elsewhere.
file(GLOB VGAS_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# Without link-time optimisation (pybind11 adds it by default): the bindings only call into the
# libraries, which are not built for it, and it was 7 s of a serial link in every fresh build.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(vgas_python MODULE ${VGAS_PYTHON_SOURCES})
set(VGAS_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/vgas)
set_target_properties(vgas_python PROPERTIES OUTPUT_NAME _vgas LIBRARY_OUTPUT_DIRECTORY ${VGAS_PYTHON_PACKAGE_DIR})
target_link_libraries(vgas_python PRIVATE vgas_compare vgas_warnings)
# One translation unit: pybind11's headers cost ~10 s of CPU per file (docs/architecture.md, "Build time").
set_target_properties(vgas_python PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)

# The package's Python files, copied beside the extension at every build that changes them.
file(GLOB VGAS_PYTHON_PACKAGE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vgas/*.py)
set(copied "")
foreach(f ${VGAS_PYTHON_PACKAGE})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${VGAS_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${VGAS_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${f} VERBATIM)
  list(APPEND copied ${VGAS_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(vgas_python_package ALL DEPENDS ${copied})
add_dependencies(vgas_python vgas_python_package)

# Debian's interpreter reads dist-packages, others site-packages: the prefix's folder of this one.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import sys, sysconfig; p = sysconfig.get_path('platlib', 'posix_prefix', vars={'base': '', 'platbase': ''}).lstrip('/'); print(p.replace('site-packages', 'dist-packages') if any(s.endswith('dist-packages') for s in sys.path) else p)"
  OUTPUT_VARIABLE VGAS_PYTHON_DEFAULT_INSTALL_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
set(VGAS_PYTHON_INSTALL_DIR ${VGAS_PYTHON_DEFAULT_INSTALL_DIR} CACHE STRING
    "where `cmake --install` puts the package vgas, relative to the install prefix")
install(TARGETS vgas_python LIBRARY DESTINATION ${VGAS_PYTHON_INSTALL_DIR}/vgas)
install(FILES ${VGAS_PYTHON_PACKAGE} DESTINATION ${VGAS_PYTHON_INSTALL_DIR}/vgas)

# The pytest suite (python/tests, with the examples/), run by ctest with the same interpreter, on
# this build's module and CLI.
if(BUILD_TESTING)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, h5py, matplotlib" RESULT_VARIABLE VGAS_PYTEST_MISSING
                  OUTPUT_QUIET ERROR_QUIET)
  if(VGAS_PYTEST_MISSING)
    message(WARNING "vgas: ${Python3_EXECUTABLE} lacks pytest, h5py or matplotlib (scripts/install-deps): the Python tests are not registered")
  else()
    # One ctest test per file, so that `ctest -j` runs them side by side.
    file(GLOB VGAS_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
    foreach(t ${VGAS_PYTHON_TESTS})
      get_filename_component(name ${t} NAME_WE)
      add_test(NAME python.${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
               WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      set_tests_properties(python.${name} PROPERTIES LABELS fast
                           ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;VGAS_EXE=$<TARGET_FILE:vgas>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
    endforeach()
  endif()
endif()
