target_sources(canyon_core PRIVATE
  euler_chart.cpp
  feature_solver.cpp
  methods.cpp
  more_thuente.cpp
  ndt_solver.cpp
  result.cpp
  solver.cpp
)
