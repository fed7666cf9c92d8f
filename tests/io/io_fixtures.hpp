#pragma once
// Shared by the I/O tests: generated clouds, files written byte by byte (independently of canyon's writers),
// and checks on InputError messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>

#include "core/types/point_cloud.hpp"

namespace canyon::test {

// n points with every attribute (intensity, ring, time, label, moving) unless `attributes` is false; no point
// is NaN or (0, 0, 0), so a read returns all of them.
PointCloud make_cloud(std::size_t n, bool attributes = true, uint32_t seed = 7);

void write_file(const std::filesystem::path& path, const std::string& bytes);
std::string read_file(const std::filesystem::path& path);

// Appends v's bytes, little-endian (or big-endian when asked).
template <typename T>
void put(std::string& out, T v, bool big_endian = false) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big_endian) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

// The message of the InputError that fn throws; a test failure when it throws nothing or something else.
std::string input_error_of(const std::function<void()>& fn);

// Positions and every attribute equal, value for value.
void expect_same_cloud(const PointCloud& expected, const PointCloud& actual);

}  // namespace canyon::test

// fn throws InputError whose message contains every listed fragment (the file name is always one of them).
#define EXPECT_INPUT_ERROR(fn, ...)                                                             \
  do {                                                                                          \
    const std::string canyon_message_ = ::canyon::test::input_error_of(fn);                     \
    for (const std::string& canyon_fragment_ : std::initializer_list<std::string>{__VA_ARGS__}) \
      EXPECT_NE(canyon_message_.find(canyon_fragment_), std::string::npos)                      \
          << "message: " << canyon_message_ << "\nmissing: " << canyon_fragment_;               \
  } while (0)
