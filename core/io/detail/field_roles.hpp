#pragma once
// Which PointCloud attribute a file's field feeds, by name: the same vocabulary for PCD and PLY.
#include <filesystem>
#include <vector>

#include "core/io/detail/scalar_field.hpp"

namespace canyon::io_detail {

enum class FieldRole : uint8_t { kIgnored, kX, kY, kZ, kIntensity, kRing, kTime, kLabel, kMoving };

// One role per field. Where several names alias one attribute (time, t, timestamp, ...), the first name of
// the alias list wins and the others are ignored. Throws when x, y or z is missing, a mapped name appears
// twice, or a mapped field has more than one element.
std::vector<FieldRole> assign_field_roles(const std::vector<FieldSpec>& fields, const std::filesystem::path& file);

}  // namespace canyon::io_detail
