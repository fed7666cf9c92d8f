#include <exception>
#include <iostream>
#include <map>

#include "tools/canyon/commands.hpp"
#include "tools/canyon/steady_heap.hpp"

int main(int argc, char** argv) {
  canyon::keep_freed_memory();
  CLI::App app{"canyon: LiDAR registration and odometry on the CPU (OpenMP) or an NVIDIA GPU (CUDA)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("canyon ") + CANYON_VERSION);

  std::map<CLI::App*, canyon::cli::Command> commands;
  auto add = [&](canyon::cli::Command (*adder)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    canyon::cli::Command run = adder(app);
    commands[app.get_subcommands({}).at(before)] = run;
  };
  add(canyon::cli::add_odometry_command);
  add(canyon::cli::add_register_command);
  add(canyon::cli::add_eval_command);
  add(canyon::cli::add_simulate_command);
  add(canyon::cli::add_bench_command);
  add(canyon::cli::add_methods_command);
  add(canyon::cli::add_inspect_command);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (auto& [sub, run] : commands) {
      if (sub->parsed()) return run();
    }
  } catch (const std::exception& e) {
    std::cerr << "canyon: error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
