#pragma once
// Math functions callable from host and device code alike, for Kokkos 3.4 (where they live in
// Kokkos::Experimental) and 4.x (Kokkos::) without naming either: the global C functions have
// device overloads under CUDA.

#include <Kokkos_Macros.hpp>

#include <cmath>

namespace spsph::math {

KOKKOS_INLINE_FUNCTION double sqrt(double x) { return ::sqrt(x); }
KOKKOS_INLINE_FUNCTION double floor(double x) { return ::floor(x); }
KOKKOS_INLINE_FUNCTION double abs(double x) { return ::fabs(x); }
KOKKOS_INLINE_FUNCTION double pow(double x, double y) { return ::pow(x, y); }
KOKKOS_INLINE_FUNCTION double expm1(double x) { return ::expm1(x); }
KOKKOS_INLINE_FUNCTION double log1p(double x) { return ::log1p(x); }

template <class T>
KOKKOS_INLINE_FUNCTION constexpr T square(T x) {
  return x * x;
}
template <class T>
KOKKOS_INLINE_FUNCTION constexpr T cube(T x) {
  return x * x * x;
}
template <class T>
KOKKOS_INLINE_FUNCTION constexpr T min(T a, T b) {
  return a < b ? a : b;
}
template <class T>
KOKKOS_INLINE_FUNCTION constexpr T max(T a, T b) {
  return a < b ? b : a;
}
template <class T>
KOKKOS_INLINE_FUNCTION constexpr T clamp(T x, T lo, T hi) {
  return x < lo ? lo : (hi < x ? hi : x);
}

constexpr double pi = 3.14159265358979323846;

}  // namespace spsph::math
