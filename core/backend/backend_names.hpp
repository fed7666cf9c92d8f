#pragma once
// The backends by name, listed once: the CLI's --backend, `canyon bench --backends`, the method registry and
// the tests read this list. Which of them this build and machine can run is the factory's business
// (tools/backends/backend_factory.hpp); core knows only the names.
#include <string>
#include <vector>

namespace canyon {

enum class BackendKind { kAuto, kCpu, kCuda };

struct BackendName {
  BackendKind kind;
  std::string name;
  std::string description;
};

// auto, cpu, cuda, in that order.
const std::vector<BackendName>& backend_names();
// The concrete backends (cpu, cuda), the ones a method can run on.
std::vector<std::string> concrete_backend_names();
// Throws InputError listing the known names.
BackendKind parse_backend_kind(const std::string& name);
const std::string& backend_name(BackendKind kind);

}  // namespace canyon
