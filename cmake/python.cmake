# The Python module `vgas` (python/, docs/python.md): on by default where Python 3 (interpreter and
# headers), NumPy and pybind11 are found; a build without them leaves the module out and adds no
# dependency. -DVGAS_PYTHON=OFF leaves it out where they are installed.
option(VGAS_PYTHON "build the Python module vgas where Python 3, NumPy and pybind11 are found" ON)
set(VGAS_PYTHON_BUILT OFF)
if(VGAS_PYTHON)
  # Debian's interpreter, the one python3-numpy, python3-h5py and pybind11-dev serve: the first
  # python3 on PATH may be another installation without them (on the project's machines, pyenv's).
  # -DPython3_EXECUTABLE=/path/to/python3 builds for another interpreter.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the interpreter the Python module is built for")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE VGAS_NUMPY_MISSING
                    OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND AND NOT VGAS_NUMPY_MISSING)
    set(VGAS_PYTHON_BUILT ON)
    message(STATUS "vgas: Python module for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")
    # The module is a shared object that links the static libraries of core/ ... compare/: they are
    # compiled position-independent, without semantic interposition, so that the code of the CLI
    # stays what it was (docs/python.md, "Cost").
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    add_compile_options(-fno-semantic-interposition)
  else()
    message(STATUS "vgas: building without the Python module (needs Python 3 with its headers, NumPy and "
                   "pybind11: scripts/install-deps)")
  endif()
endif()
