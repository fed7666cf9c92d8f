#include "core/version.hpp"

namespace canyon {

std::string version() { return CANYON_VERSION; }
std::string git_revision() { return CANYON_GIT_REVISION; }

}  // namespace canyon
