// SPDX-License-Identifier: MIT
// Points, vectors and weighted points (spheres) in R^3, on any number type FT.
#pragma once
#include "geometry/number.hpp"

#include <array>

namespace sliverkit::geometry {

template <class FT>
struct Vec3 {
  FT x{0}, y{0}, z{0};
  Vec3() = default;
  Vec3(FT x_, FT y_, FT z_) : x(std::move(x_)), y(std::move(y_)), z(std::move(z_)) {}
};

template <class FT> Vec3<FT> operator+(const Vec3<FT>& a, const Vec3<FT>& b) {
  return {FT(a.x + b.x), FT(a.y + b.y), FT(a.z + b.z)};
}
template <class FT> Vec3<FT> operator-(const Vec3<FT>& a, const Vec3<FT>& b) {
  return {FT(a.x - b.x), FT(a.y - b.y), FT(a.z - b.z)};
}
template <class FT> Vec3<FT> operator*(const FT& s, const Vec3<FT>& a) {
  return {FT(s * a.x), FT(s * a.y), FT(s * a.z)};
}
template <class FT> FT dot(const Vec3<FT>& a, const Vec3<FT>& b) {
  return FT(a.x * b.x + a.y * b.y + a.z * b.z);
}
template <class FT> FT squared_norm(const Vec3<FT>& a) { return dot(a, a); }
template <class FT> FT squared_distance(const Vec3<FT>& a, const Vec3<FT>& b) {
  return squared_norm(a - b);
}
template <class FT> Vec3<FT> cross(const Vec3<FT>& a, const Vec3<FT>& b) {
  return {FT(a.y * b.z - a.z * b.y), FT(a.z * b.x - a.x * b.z), FT(a.x * b.y - a.y * b.x)};
}
/// det[a; b; c] = a . (b x c): six times the signed volume of the tetrahedron (0, a, b, c),
/// positive when a, b, c form a right-handed frame.
template <class FT> FT det3(const Vec3<FT>& a, const Vec3<FT>& b, const Vec3<FT>& c) {
  return dot(a, cross(b, c));
}
template <class FT> bool operator==(const Vec3<FT>& a, const Vec3<FT>& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

/// A weighted point p^ = (p, P^2): a sphere with centre p and weight P^2 (the squared
/// radius, possibly negative = imaginary radius).  Section 3, "Weighted points".
template <class FT>
struct WeightedPoint {
  Vec3<FT> point;
  FT weight{0};
};

/// A sphere given by centre and squared radius; the same data as a weighted point.
template <class FT>
using Sphere = WeightedPoint<FT>;

template <class To, class From>
Vec3<To> convert(const Vec3<From>& v) {
  return {Convert<To>::from(v.x), Convert<To>::from(v.y), Convert<To>::from(v.z)};
}
template <class To, class From>
WeightedPoint<To> convert(const WeightedPoint<From>& p) {
  return {convert<To>(p.point), Convert<To>::from(p.weight)};
}

}  // namespace sliverkit::geometry
