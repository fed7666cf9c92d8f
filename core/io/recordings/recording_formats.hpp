#pragma once
// One open and one inspect function per recording format; core/io/recording.cpp picks one by path.
#include <filesystem>
#include <memory>

#include "core/io/recording.hpp"

namespace canyon::io_detail {


}  // namespace canyon::io_detail
