#pragma once
// What the writers store: x y z and every attribute the cloud carries, in a fixed order and type, and the
// packing of those fields into the layouts the formats use.
#include <cstddef>
#include <string>
#include <vector>

#include "core/io/detail/field_roles.hpp"
#include "core/types/point_cloud.hpp"

namespace canyon::io_detail {

struct OutputField {
  FieldRole role;
  FieldSpec spec;
};

// x y z (F4), then intensity (F4), ring (U2), time (F4), label (U1), moving (U1), each where present.
std::vector<OutputField> output_fields(const PointCloud& cloud);
std::vector<FieldSpec> specs_of(const std::vector<OutputField>& fields);
std::size_t record_bytes(const std::vector<OutputField>& fields);

// Point after point, each point's fields side by side.
void append_interleaved(std::string& out, const PointCloud& cloud, const std::vector<OutputField>& fields,
                        bool big_endian);
// Field after field (PCD binary_compressed before compression), little-endian.
void append_field_major(std::string& out, const PointCloud& cloud, const std::vector<OutputField>& fields);
// A line per point, values separated by one space, each the shortest text that reads back exactly.
void append_text_lines(std::string& out, const PointCloud& cloud, const std::vector<OutputField>& fields);

}  // namespace canyon::io_detail
