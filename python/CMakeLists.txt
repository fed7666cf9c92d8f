# The Python module `canyon` (pybind11): build/python/canyon*.so, for Debian's interpreter, which has numpy
# (a pyenv python3 earlier on PATH may lack it). -DPython3_EXECUTABLE=... picks another.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the interpreter the canyon module is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 CONFIG REQUIRED)

# NO_EXTRAS: no LTO or stripping; the work is in the canyon libraries, compiled as for the CLI.
pybind11_add_module(canyon_python MODULE NO_EXTRAS
  canyon_module.cpp
  arrays.cpp
  io_bindings.cpp
  registration_bindings.cpp
  eval_bindings.cpp
  sim_bindings.cpp
)
target_link_libraries(canyon_python PRIVATE canyon canyon_sim)
# The static libraries' symbols stay inside the module: exported, every call between them (nanoflann's recursive
# search among them) went through the PLT, and a warm register of the real pair took 0.5-3.5% longer.
target_link_options(canyon_python PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(canyon_python PROPERTIES OUTPUT_NAME canyon LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)

if(CANYON_BUILD_TESTS)
  # The tests compare with the CLI, so they run it: the build's own.
  add_test(NAME python_bindings
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_bindings PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;OMP_NUM_THREADS=2;CANYON_CLI=$<TARGET_FILE:canyon_cli>")
endif()
