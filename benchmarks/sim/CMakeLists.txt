# Simulation rate of `canyon simulate` (issue 3 asks for 20 HDL-32E frames/s on 2 cores, writing included).
find_package(CLI11 REQUIRED)
add_executable(canyon_sim_benchmark sim_rate.cpp)
target_link_libraries(canyon_sim_benchmark PRIVATE canyon_sim CLI11::CLI11 OpenMP::OpenMP_CXX)
