target_sources(canyon_core PRIVATE
  methods.cpp
  result.cpp
  solver.cpp
)
