# canyon_cuda: the CUDA backend. Kernels call the same core/math functions as the CPU backend.
add_library(canyon_cuda
  covariances.cu
  cuda_backend.cpp
  device_context.cpp
  deskew.cu
  device_probe.cu
  downsample.cu
  knn.cu
  linearize.cu
  merge_parts.cu
  neighbor_grid.cu
  sort_by_voxel.cu
  transfer.cpp
  voxel_map.cu
)
add_library(canyon::cuda ALIAS canyon_cuda)
# The static runtime keeps the binaries independent of the host's CUDA installation.
target_link_libraries(canyon_cuda PUBLIC canyon_core CUDA::cudart_static)
# No fused multiply-adds, as the CPU backend builds with -ffp-contract=off: both backends then round every
# product and sum alike, so neighbour choices, voxel assignments and per-point factors agree bit for bit.
target_compile_options(canyon_cuda PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:-fmad=false>
                       $<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>)
install(TARGETS canyon_cuda EXPORT canyonTargets)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/canyon/cuda
        FILES_MATCHING PATTERN "*.hpp")
