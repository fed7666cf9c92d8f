#pragma once
// The figures of a report are drawn by the one renderer, benchmarks/report/render.py (Python with Debian's
// matplotlib and numpy), for `canyon bench` and the Snakemake workflow alike. The interpreter is the one
// found at configure time (CANYON_BENCH_PYTHON), or $CANYON_PYTHON. The script is $CANYON_BENCH_RENDERER, else
// share/canyon/render.py beside the running program's bin/ (an install, wherever it was moved), else the source
// tree's (a build tree).
#include <filesystem>
#include <string>

namespace canyon::bench {

struct Renderer {
  std::string python;
  std::filesystem::path script;
};

Renderer find_renderer();

// Empty when the interpreter runs and imports matplotlib and numpy; else what is missing and how to get it.
std::string renderer_problem(const Renderer& renderer);

// Draws the figures summary.json in `report_dir` lists. Throws InputError when the renderer is missing
// or fails.
void render_figures(const Renderer& renderer, const std::filesystem::path& report_dir);

}  // namespace canyon::bench
