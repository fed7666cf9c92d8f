#include "core/io/detail/field_roles.hpp"

#include <string>
#include <utility>

#include "core/io/detail/file_bytes.hpp"

namespace canyon::io_detail {
namespace {

struct RoleNames {
  FieldRole role;
  std::vector<const char*> names;  // preferred first
};

// Relative time names come before absolute ones, so a file carrying both keeps the offsets.
const std::vector<RoleNames>& role_names() {
  static const std::vector<RoleNames> table = {
      {FieldRole::kX, {"x"}},
      {FieldRole::kY, {"y"}},
      {FieldRole::kZ, {"z"}},
      {FieldRole::kIntensity, {"intensity", "scalar_intensity", "i"}},  // scalar_intensity: CloudCompare's PLY
      {FieldRole::kRing, {"ring", "channel", "line"}},  // channel: Hesai, Livox; line: Livox CustomMsg
      {FieldRole::kTime, {"time", "t", "offset_time", "timestamp", "time_stamp"}},
      {FieldRole::kLabel, {"label"}},
      {FieldRole::kMoving, {"moving"}},
  };
  return table;
}

std::string field_list(const std::vector<FieldSpec>& fields) {
  std::string out;
  for (const auto& f : fields) out += (out.empty() ? "" : " ") + f.name;
  return out;
}

}  // namespace

std::vector<FieldRole> assign_field_roles(const std::vector<FieldSpec>& fields, const std::filesystem::path& file) {
  std::vector<FieldRole> roles(fields.size(), FieldRole::kIgnored);
  for (const auto& entry : role_names()) {
    for (const char* name : entry.names) {
      std::size_t found = fields.size();
      for (std::size_t k = 0; k < fields.size(); ++k) {
        if (fields[k].name != name) continue;
        if (found != fields.size()) throw_file_error(file, "field '" + fields[k].name + "' appears twice");
        found = k;
      }
      if (found == fields.size()) continue;
      if (fields[found].count != 1) {
        throw_file_error(file, "field '" + fields[found].name + "' has " + std::to_string(fields[found].count) +
                                   " elements per point, expected 1");
      }
      roles[found] = entry.role;
      break;
    }
  }
  const std::pair<FieldRole, const char*> axes[] = {{FieldRole::kX, "x"}, {FieldRole::kY, "y"}, {FieldRole::kZ, "z"}};
  for (const auto& [role, axis] : axes) {
    bool present = false;
    for (FieldRole r : roles) present = present || r == role;
    if (!present) throw_file_error(file, std::string("no '") + axis + "' field (fields: " + field_list(fields) + ")");
  }
  return roles;
}

}  // namespace canyon::io_detail
