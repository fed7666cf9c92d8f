#pragma once
// Shared by the fuzz targets: the input as a file under this process's own temporary directory (canyon's readers
// take paths), and the checks every cloud a reader returns must pass.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/types/point_cloud.hpp"
#include "core/types/trajectory.hpp"

namespace canyon::fuzz {

// A directory of this process's own under $TMPDIR (or /tmp), made on first use and removed at exit.
const std::filesystem::path& scratch_dir();

// The input written to scratch_dir() / name (replaced); returns that path.
std::filesystem::path write_input(const uint8_t* data, std::size_t size, const std::string& name);

// Aborts, a finding for the fuzzer, with the reason on stderr.
[[noreturn]] void fail(const std::string& what);

// Aborts when a position is NaN/Inf (readers drop such points) or an attribute's length differs from the points'.
void check_cloud(const PointCloud& cloud);

// Aborts when a pose holds NaN/Inf (readers reject non-finite numbers) or stamps and poses differ in count.
void check_trajectory(const Trajectory& trajectory);

}  // namespace canyon::fuzz
