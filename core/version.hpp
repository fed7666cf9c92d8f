#pragma once
#include <string>

namespace canyon {

// "0.1.0", and the short git revision the library was built from ("unknown" outside a checkout).
std::string version();
std::string git_revision();

}  // namespace canyon
