#pragma once
// Tests run every shared behaviour over method x backend, so a backend cannot silently skip a method.
// A backend that is not present here (the GPU on a machine without one) skips with the reason.
#include <cctype>
#include <memory>
#include <string>
#include <vector>

#include "tools/backends/backend_factory.hpp"

namespace canyon::test {

inline std::vector<std::string> test_backends() { return concrete_backend_names(); }

// A gtest parameter name from any text: every character but letters and digits becomes '_'.
inline std::string identifier(std::string s) {
  for (char& c : s) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return s;
}

// nullptr with *why set when the backend is not usable on this machine.
inline std::unique_ptr<Backend> make_test_backend(const std::string& name, std::string* why) {
  if (name == "cuda" && !cuda_backend_available(why)) return nullptr;
  return make_backend(parse_backend_kind(name), 0);
}

}  // namespace canyon::test

#define CANYON_TEST_BACKEND(var, name)                                     \
  std::string var##_why;                                                   \
  auto var = ::canyon::test::make_test_backend((name), &var##_why);        \
  if (!var) GTEST_SKIP() << "backend " << (name) << ": " << var##_why
