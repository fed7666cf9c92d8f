#include "tools/bench/renderer.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/types/error.hpp"

namespace canyon::bench {
namespace {

// Runs a program with arguments (no shell, so paths need no quoting); returns its exit status, 127 when it
// cannot be started.
int run_program(const std::vector<std::string>& args, bool quiet) {
  std::fflush(nullptr);  // or the child would repeat what is still buffered
  const pid_t pid = fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    if (quiet) {
      std::freopen("/dev/null", "w", stdout);
      std::freopen("/dev/null", "w", stderr);
    }
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

std::string from_env(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

// PREFIX/share/canyon/render.py for a program at PREFIX/bin/canyon, when it is there.
std::filesystem::path installed_script() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const std::filesystem::path script = exe.parent_path().parent_path() / "share" / "canyon" / "render.py";
  return std::filesystem::exists(script, ec) ? script : std::filesystem::path();
}

}  // namespace

Renderer find_renderer() {
  const std::filesystem::path installed = installed_script();
  const std::string fallback = installed.empty() ? std::string(CANYON_BENCH_RENDERER) : installed.string();
  return {from_env("CANYON_PYTHON", CANYON_BENCH_PYTHON), from_env("CANYON_BENCH_RENDERER", fallback)};
}

std::string renderer_problem(const Renderer& r) {
  if (!std::filesystem::exists(r.script)) return "the report renderer " + r.script.string() + " is missing";
  if (run_program({r.python, "-c", "import matplotlib, numpy"}, true) != 0) {
    return "the figures need " + r.python +
           " with matplotlib and numpy (Debian: apt-get install python3-matplotlib python3-numpy; another "
           "interpreter: set CANYON_PYTHON)";
  }
  return "";
}

void render_figures(const Renderer& r, const std::filesystem::path& report_dir) {
  const std::string problem = renderer_problem(r);
  if (!problem.empty()) throw InputError(problem + "; the tables and summary.json are written, the figures are not");
  const int status = run_program({r.python, r.script.string(), report_dir.string()}, false);
  if (status != 0) {
    throw InputError(r.script.string() + " failed (exit status " + std::to_string(status) + ") on " +
                     report_dir.string());
  }
}

}  // namespace canyon::bench
