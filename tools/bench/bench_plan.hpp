#pragma once
// What a benchmark runs: every chosen method of the registry on every sequence and available backend, one
// run directory per (sequence, method, backend) under the report. `canyon bench` runs the plan in process;
// the Snakemake workflow asks `canyon bench plan` for the same plan, so both name and lay out runs alike.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/backend/backend_names.hpp"
#include "core/io/sequence.hpp"

namespace canyon::bench {

struct PlannedSequence {
  std::string label;  // the directory's (or recording's) name: names the runs, tables and figures
  Sequence sequence;  // opened, so a malformed side file fails before hours of running
};

struct BenchJob {
  std::size_t sequence = 0;  // into BenchPlan::sequences
  std::string method;
  std::string backend;        // a concrete backend (core/backend/backend_names.hpp)
  std::filesystem::path dir;  // relative to the report: runs/<label>/<method>/<backend>
};

struct SkippedBackend {
  std::string backend, reason;
};

struct BenchPlan {
  std::vector<std::string> methods, backends;
  std::vector<SkippedBackend> skipped;
  std::vector<PlannedSequence> sequences;
  std::vector<BenchJob> jobs;  // sequence by sequence, methods in registry order, then backends
};

struct PlanRequest {
  std::vector<std::string> methods{"all"};  // "all" or registry names
  std::vector<std::string> backends = concrete_backend_names();
  std::vector<std::string> sequences;
  double period = 0.1;
  RecordingOptions recording;  // for sequences that are bags or pcaps
  // Keep every backend asked for, available here or not: a cluster's nodes may have the GPU the
  // submitting machine lacks.
  bool assume_available = false;
};

// Throws InputError for an unknown method or backend, a sequence that cannot be opened, two sequences
// with one name, or no backend left.
BenchPlan make_plan(const PlanRequest& request);

// "all" expands to the registry; names keep the registry's order, each once.
std::vector<std::string> expand_methods(const std::vector<std::string>& names);

std::filesystem::path run_dir(const std::string& label, const std::string& method, const std::string& backend);

nlohmann::json to_json(const BenchPlan& plan);

}  // namespace canyon::bench
