// Helpers for absl::Status propagation.
//
//   FW_RETURN_IF_ERROR(DoThing());
//   FW_ASSIGN_OR_RETURN(auto seq, Sequence::Open(dir));
#ifndef FLOORWATCH_CORE_COMMON_STATUS_MACROS_H_
#define FLOORWATCH_CORE_COMMON_STATUS_MACROS_H_

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#define FW_RETURN_IF_ERROR(expr)                \
  do {                                          \
    const ::absl::Status _fw_status = (expr);   \
    if (!_fw_status.ok()) return _fw_status;    \
  } while (0)

#define FW_STATUS_CONCAT_INNER(a, b) a##b
#define FW_STATUS_CONCAT(a, b) FW_STATUS_CONCAT_INNER(a, b)

#define FW_ASSIGN_OR_RETURN(lhs, expr) \
  FW_ASSIGN_OR_RETURN_IMPL(FW_STATUS_CONCAT(_fw_statusor_, __LINE__), lhs, expr)

#define FW_ASSIGN_OR_RETURN_IMPL(statusor, lhs, expr) \
  auto statusor = (expr);                             \
  if (!statusor.ok()) return statusor.status();       \
  lhs = std::move(statusor).value()

namespace floorwatch {

// Returns `status` with `context: ` prepended to its message, same code.
inline absl::Status Annotate(const absl::Status& status, std::string_view context) {
  if (status.ok()) return status;
  return absl::Status(status.code(), std::string(context) + ": " + std::string(status.message()));
}

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_COMMON_STATUS_MACROS_H_
