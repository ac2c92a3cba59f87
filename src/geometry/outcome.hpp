// SPDX-License-Identifier: MIT
// Result of a construction that may not exist: degenerate input (coplanar tetrahedron,
// collinear triangle, coincident points) or, for interval arithmetic, a decision the
// enclosure cannot certify.  Never a division by zero, never a NaN.
#pragma once
#include "geometry/enum_names.hpp"
#include "geometry/number.hpp"

#include <optional>
#include <stdexcept>
#include <string>

namespace sliverkit::geometry {

enum class Status {
  ok,          ///< the value exists and was computed
  degenerate,  ///< exactly degenerate input: the construction does not exist
  uncertain,   ///< interval arithmetic could not decide (ill-conditioned): use the exact path
};

inline constexpr std::array<EnumName<Status>, 3> kStatusNames{{
    {Status::ok, "ok"}, {Status::degenerate, "degenerate"}, {Status::uncertain, "uncertain"}}};

inline const char* to_string(Status s) { return name_of(kStatusNames, s); }

template <class T>
class Outcome {
 public:
  Outcome(T value) : status_(Status::ok), value_(std::move(value)) {}  // NOLINT: implicit
  static Outcome failure(Status s, const char* why) { return Outcome(s, why); }

  Status status() const { return status_; }
  bool ok() const { return status_ == Status::ok; }
  explicit operator bool() const { return ok(); }
  /// Why the value does not exist ("" when ok()).
  const char* reason() const { return reason_; }
  const T& value() const {
    if (!value_) throw std::logic_error(std::string("no value: ") + reason_);
    return *value_;
  }
  const T& operator*() const { return value(); }
  const T* operator->() const { return &value(); }

 private:
  Outcome(Status s, const char* why) : status_(s), reason_(why) {}
  Status status_;
  std::optional<T> value_;
  const char* reason_ = "";
};

/// Maps the sign of a quantity that must be non-zero (a determinant) to a failure status,
/// or returns nullopt when it is certainly non-zero.
inline std::optional<Status> nonzero_failure(Sign s) {
  if (s == Sign::zero) return Status::degenerate;
  if (s == Sign::uncertain) return Status::uncertain;
  return std::nullopt;
}

}  // namespace sliverkit::geometry
