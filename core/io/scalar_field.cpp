#include "core/io/detail/scalar_field.hpp"

namespace canyon::io_detail {

std::string describe(ScalarType t) {
  const char kind = t.kind == ScalarKind::kFloat ? 'F' : t.kind == ScalarKind::kUnsigned ? 'U' : 'I';
  return kind + std::to_string(t.size);
}

}  // namespace canyon::io_detail
