# canyon_bench: the benchmark suite behind `canyon bench` (issue 5): the plan of runs, the runs, and the
# report computed from the runs' files. The figures come from benchmarks/report/render.py.
add_library(canyon_bench
  bench_plan.cpp
  box_stats.cpp
  consistency.cpp
  figure_plan.cpp
  frame_factors.cpp
  renderer.cpp
  report.cpp
  run_evaluation.cpp
  run_files.cpp
  run_job.cpp
  tables.cpp
)
target_link_libraries(canyon_bench PUBLIC canyon PRIVATE OpenMP::OpenMP_CXX)

# The renderer needs a Python with matplotlib and numpy: the python3 on PATH when it has them, else
# Debian's own (a pyenv or venv python3 often lacks the Debian packages). CANYON_PYTHON overrides at run time.
set(CANYON_BENCH_PYTHON "" CACHE STRING "Python interpreter for the benchmark report's figures (empty: detect)")
set(bench_python "${CANYON_BENCH_PYTHON}")
if(NOT bench_python)
  find_program(path_python3 NAMES python3 NO_CACHE)
  set(bench_python python3)
  foreach(candidate ${path_python3} /usr/bin/python3)
    execute_process(COMMAND ${candidate} -c "import matplotlib, numpy" RESULT_VARIABLE has_matplotlib
                    OUTPUT_QUIET ERROR_QUIET)
    if(has_matplotlib EQUAL 0)
      set(bench_python ${candidate})
      break()
    endif()
  endforeach()
  message(STATUS "canyon bench: figures drawn with ${bench_python}")
endif()
target_compile_definitions(canyon_bench PRIVATE
  CANYON_BENCH_PYTHON="${bench_python}"
  CANYON_BENCH_RENDERER="${PROJECT_SOURCE_DIR}/benchmarks/report/render.py")

# The renderer and its modules go where an installed canyon finds them, relative to its own bin/.
install(FILES ${PROJECT_SOURCE_DIR}/benchmarks/report/render.py ${PROJECT_SOURCE_DIR}/benchmarks/report/boxplot_figures.py
              ${PROJECT_SOURCE_DIR}/benchmarks/report/cost_figure.py ${PROJECT_SOURCE_DIR}/benchmarks/report/factor_figure.py
              ${PROJECT_SOURCE_DIR}/benchmarks/report/figure_style.py
              ${PROJECT_SOURCE_DIR}/benchmarks/report/trajectory_figures.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/canyon)
