#pragma once
// Each subcommand of the canyon CLI registers itself on the app; main() runs the chosen one and turns
// every canyon error into a message on stderr and a non-zero exit code.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace canyon::cli {

using Command = std::function<int()>;

// Each adds its subcommand to `app` and returns what runs it.
Command add_odometry_command(CLI::App& app);
Command add_register_command(CLI::App& app);
Command add_eval_command(CLI::App& app);
Command add_simulate_command(CLI::App& app);
Command add_bench_command(CLI::App& app);
Command add_methods_command(CLI::App& app);
Command add_inspect_command(CLI::App& app);

// The registry as the Markdown table `canyon methods` prints and the README holds.
std::string methods_markdown();

}  // namespace canyon::cli
