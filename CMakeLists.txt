cmake_minimum_required(VERSION 3.24)
project(canyon VERSION 0.1.0 LANGUAGES CXX)

# CUDA is optional: AUTO builds the GPU backend when nvcc is found, ON insists, OFF skips it.
set(CANYON_CUDA "AUTO" CACHE STRING "Build the CUDA backend: AUTO, ON or OFF")
set_property(CACHE CANYON_CUDA PROPERTY STRINGS AUTO ON OFF)
option(CANYON_CUDA_ALL_ARCHS "Build for sm_80, 86, 89 and 90 (default: sm_90 plus PTX)" OFF)
option(CANYON_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CANYON_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(CANYON_PYTHON "Build the Python module `canyon` (python/, pybind11)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# x86-64-v3 (AVX2, BMI2, F16C) is on every machine canyon targets here (the 2-core CI kind and the GPU
# hosts); set CANYON_X86_ISA to "" for an older CPU. Fused multiply-adds stay off where parity needs it.
set(CANYON_X86_ISA "x86-64-v3" CACHE STRING "-march level for host code (empty: compiler default)")
# The flag is part of canyon_core's interface: Eigen's fixed-size types change alignment with AVX, so code
# that links canyon (host code under nvcc included) must be compiled for the same ISA.
set(CANYON_ISA_FLAGS "")
if(CANYON_X86_ISA AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(CANYON_ISA_FLAGS -march=${CANYON_X86_ISA})
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)
find_package(tsl-robin-map REQUIRED)
find_package(liblzf REQUIRED)
find_package(Threads REQUIRED)
include(cmake/recording_libraries.cmake)

set(CANYON_HAVE_CUDA OFF)
if(NOT CANYON_CUDA STREQUAL "OFF")
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(CANYON_CUDA_ALL_ARCHS)
      set(CMAKE_CUDA_ARCHITECTURES 80-real 86-real 89-real 90-real 90-virtual)
    elseif(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      set(CMAKE_CUDA_ARCHITECTURES 90-real 90-virtual)
    endif()
    enable_language(CUDA)
    find_package(CUDAToolkit REQUIRED)
    set(CMAKE_CUDA_STANDARD 17)
    set(CANYON_HAVE_CUDA ON)
  elseif(CANYON_CUDA STREQUAL "ON")
    message(FATAL_ERROR "CANYON_CUDA=ON but no CUDA compiler was found (set CMAKE_CUDA_COMPILER or use AUTO/OFF)")
  else()
    message(STATUS "canyon: no CUDA compiler found, building the CPU backend only")
  endif()
endif()

# The git revision is recorded in every summary.json so results can be traced to code.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE CANYON_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CANYON_GIT_REVISION)
  set(CANYON_GIT_REVISION "unknown")
endif()

add_subdirectory(core)
add_subdirectory(cpu)
if(CANYON_HAVE_CUDA)
  add_subdirectory(cuda)
endif()

# The umbrella library: core plus every backend that was built, and the factory that picks one at run time.
add_library(canyon tools/backends/backend_factory.cpp)
add_library(canyon::canyon ALIAS canyon)
target_link_libraries(canyon PUBLIC canyon_core canyon_cpu)
if(CANYON_HAVE_CUDA)
  target_link_libraries(canyon PUBLIC canyon_cuda)
  target_compile_definitions(canyon PRIVATE CANYON_HAVE_CUDA=1)
endif()
install(TARGETS canyon EXPORT canyonTargets)
install(FILES tools/backends/backend_factory.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/canyon/tools/backends)

add_subdirectory(tools)
if(CANYON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CANYON_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(CANYON_PYTHON)
  add_subdirectory(python)
endif()

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/canyonConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/canyonConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/canyon)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/canyonConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(EXPORT canyonTargets NAMESPACE canyon:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/canyon)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/canyonConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/canyonConfigVersion.cmake
              cmake/recording_libraries.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/canyon)
