#include "tools/bench/bench_plan.hpp"

#include <algorithm>

#include "tools/backends/backend_factory.hpp"
#include "core/registration/methods.hpp"
#include "core/types/error.hpp"

namespace canyon::bench {
namespace {

std::vector<std::string> known_backends(const std::vector<std::string>& names) {
  const std::vector<std::string> backends = concrete_backend_names();
  for (const auto& n : names) {
    if (std::find(backends.begin(), backends.end(), n) == backends.end()) {
      std::string known;
      for (const auto& b : backends) known += (known.empty() ? "" : ", ") + b;
      throw InputError("unknown backend '" + n + "' (known: " + known + ")");
    }
  }
  std::vector<std::string> out;
  for (const auto& b : backends) {
    if (std::find(names.begin(), names.end(), b) != names.end()) out.push_back(b);
  }
  return out;
}

std::string availability(const std::string& backend) {
  std::string why;
  if (backend == "cuda" && !cuda_backend_available(&why)) return why;
  return "";
}

// Absolute, so that run summaries name the sequence wherever the report is made; a trailing '/' dropped.
std::filesystem::path absolute_dir(const std::string& s) {
  std::filesystem::path p = std::filesystem::absolute(s).lexically_normal();
  return p.has_filename() ? p : p.parent_path();
}

}  // namespace

std::vector<std::string> expand_methods(const std::vector<std::string>& names) {
  const bool all = std::find(names.begin(), names.end(), "all") != names.end();
  for (const auto& n : names) {
    if (n != "all") find_method(n);
  }
  std::vector<std::string> out;
  for (const auto& m : registered_methods()) {
    if (all || std::find(names.begin(), names.end(), m.name) != names.end()) out.push_back(m.name);
  }
  if (out.empty()) throw InputError("no method chosen (--methods all runs every registered one)");
  return out;
}

std::filesystem::path run_dir(const std::string& label, const std::string& method, const std::string& backend) {
  return std::filesystem::path("runs") / label / method / backend;
}

BenchPlan make_plan(const PlanRequest& request) {
  BenchPlan plan;
  plan.methods = expand_methods(request.methods);
  for (const auto& b : known_backends(request.backends)) {
    const std::string why_not = request.assume_available ? "" : availability(b);
    if (why_not.empty()) {
      plan.backends.push_back(b);
    } else {
      plan.skipped.push_back({b, why_not});
    }
  }
  if (plan.backends.empty()) throw InputError("no backend left to run (cpu is always available)");
  if (request.sequences.empty()) throw InputError("no sequence given (--sequences DIR...)");
  for (const auto& s : request.sequences) {
    const std::filesystem::path dir = absolute_dir(s);
    PlannedSequence p{dir.filename().string(), open_sequence(dir, request.period, request.recording)};
    for (const auto& other : plan.sequences) {
      if (other.label == p.label) {
        throw InputError("two sequences are named '" + p.label + "' (" + other.sequence.root.string() + " and " +
                         p.sequence.root.string() + "): runs and figures are named by the directory");
      }
    }
    plan.sequences.push_back(std::move(p));
  }
  for (std::size_t s = 0; s < plan.sequences.size(); ++s) {
    for (const auto& m : plan.methods) {
      for (const auto& b : plan.backends) {
        if (runs_on(find_method(m), b)) plan.jobs.push_back({s, m, b, run_dir(plan.sequences[s].label, m, b)});
      }
    }
  }
  return plan;
}

nlohmann::json to_json(const BenchPlan& plan) {
  nlohmann::json j;
  j["methods"] = plan.methods;
  j["backends"] = plan.backends;
  j["skipped_backends"] = nlohmann::json::array();
  for (const auto& s : plan.skipped) j["skipped_backends"].push_back({{"backend", s.backend}, {"reason", s.reason}});
  j["sequences"] = nlohmann::json::array();
  for (const auto& s : plan.sequences) {
    j["sequences"].push_back({{"label", s.label},
                              {"path", s.sequence.root.string()},
                              {"scans", s.sequence.size()},
                              {"ground_truth", s.sequence.ground_truth.has_value()}});
  }
  j["jobs"] = nlohmann::json::array();
  for (const auto& job : plan.jobs) {
    j["jobs"].push_back({{"sequence", plan.sequences[job.sequence].label},
                         {"method", job.method},
                         {"backend", job.backend},
                         {"dir", job.dir.string()}});
  }
  return j;
}

}  // namespace canyon::bench
