#include "core/backend/backend_names.hpp"

#include "core/types/error.hpp"

namespace canyon {

const std::vector<BackendName>& backend_names() {
  static const std::vector<BackendName> names = {
      {BackendKind::kAuto, "auto", "the GPU when one is usable, else the CPU"},
      {BackendKind::kCpu, "cpu", "OpenMP, bit-identical for any thread count"},
      {BackendKind::kCuda, "cuda", "NVIDIA GPU (CUDA and Thrust), bit-identical to the CPU where the math allows"},
  };
  return names;
}

std::vector<std::string> concrete_backend_names() {
  std::vector<std::string> out;
  for (const auto& b : backend_names()) {
    if (b.kind != BackendKind::kAuto) out.push_back(b.name);
  }
  return out;
}

BackendKind parse_backend_kind(const std::string& name) {
  std::string known;
  for (const auto& b : backend_names()) {
    if (b.name == name) return b.kind;
    known += (known.empty() ? "" : ", ") + b.name;
  }
  if (name == "gpu") return BackendKind::kCuda;
  throw InputError("unknown backend '" + name + "' (known: " + known + ")");
}

const std::string& backend_name(BackendKind kind) {
  for (const auto& b : backend_names()) {
    if (b.kind == kind) return b.name;
  }
  return backend_names().front().name;
}

}  // namespace canyon
