#pragma once
// The registry of registration methods. The CLI, the benchmarks and the tests enumerate it, so a method
// added here appears everywhere without edits elsewhere.
#include <string>
#include <vector>

#include "core/backend/backend.hpp"

namespace canyon {

struct Method {
  std::string name;
  std::string description;
  bool needs_covariances;  // the `features` stage estimates per-point covariances
  TargetKind target;
  FactorKind factor;
};

const std::vector<Method>& registered_methods();
// Throws InputError listing the known names.
const Method& find_method(const std::string& name);

}  // namespace canyon
