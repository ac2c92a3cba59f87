// SPDX-License-Identifier: MIT
// A lazily exact number for the pumping sweep: an interval enclosure (CGAL::Interval_nt,
// outward rounding) of the exact value, and a recipe computing the exact rational on demand.
// Every comparison is exact: decided by the enclosures when they are disjoint, otherwise by
// the exact values (computed once, cached, counted).  This is the "interval filter certifies
// most decisions without rationals" of the pumping engine; the sweep run on this type takes
// exactly the decisions of the sweep run on Exact (a test checks it).
#pragma once
#include "geometry/number.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <ostream>

namespace sliverkit::exudation {

using geometry::Exact;
using geometry::Interval;

class Certified {
 public:
  Certified() : Certified(Exact(0)) {}
  Certified(int x) : Certified(Exact(x)) {}  // NOLINT: implicit, like a number
  Certified(const Exact& x) : s_(std::make_shared<State>()) {  // NOLINT
    s_->iv = geometry::Convert<Interval>::from(x);
    s_->exact = x;
  }
  Certified(const Interval& iv, std::function<Exact()> make) : s_(std::make_shared<State>()) {
    s_->iv = iv;
    s_->make = std::move(make);
  }

  const Interval& enclosure() const { return s_->iv; }
  const Exact& exact() const {
    if (!s_->exact) {
      s_->exact = s_->make();
      ++exact_evaluations();
    }
    return *s_->exact;
  }
  double approx() const { return CGAL::to_double(s_->iv); }

  /// Number of exact evaluations forced by undecided comparisons (per thread).
  static size_t& exact_evaluations() {
    thread_local size_t n = 0;
    return n;
  }

  friend bool operator<(const Certified& a, const Certified& b) {
    if (a.s_ == b.s_) return false;
    if (a.s_->iv.sup() < b.s_->iv.inf()) return true;
    if (a.s_->iv.inf() >= b.s_->iv.sup()) {
      if (a.s_->iv.inf() > b.s_->iv.sup()) return false;
      // touching enclosures: equal only if both are points
      if (a.s_->iv.is_point() && b.s_->iv.is_point()) return false;
    }
    return a.exact() < b.exact();
  }
  friend bool operator>(const Certified& a, const Certified& b) { return b < a; }
  friend bool operator<=(const Certified& a, const Certified& b) { return !(b < a); }
  friend bool operator>=(const Certified& a, const Certified& b) { return !(a < b); }
  friend bool operator==(const Certified& a, const Certified& b) {
    if (a.s_ == b.s_) return true;
    if (a.s_->iv.sup() < b.s_->iv.inf() || b.s_->iv.sup() < a.s_->iv.inf()) return false;
    if (a.s_->iv.is_point() && b.s_->iv.is_point()) return a.s_->iv.inf() == b.s_->iv.inf();
    return a.exact() == b.exact();
  }
  friend bool operator!=(const Certified& a, const Certified& b) { return !(a == b); }
  friend std::ostream& operator<<(std::ostream& os, const Certified& x) { return os << x.exact(); }

 private:
  struct State {
    Interval iv;
    std::optional<Exact> exact;
    std::function<Exact()> make;
  };
  std::shared_ptr<State> s_;
};

inline const Exact& exact_value(const Exact& x) { return x; }
inline const Exact& exact_value(const Certified& x) { return x.exact(); }

}  // namespace sliverkit::exudation
