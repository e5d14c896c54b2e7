#pragma once
// Symmetric 3x3 tensor (stress, strain rate) with the invariants the constitutive models need.
// Constitutive models work in 3D; plane strain is the case e_zz = e_xz = e_yz = 0 with sigma_zz
// evolving, and StressLayout maps between this and a stress-point's stored components.
//
// Sign convention: tension positive (as in the thesis, Chapter 3).

#include <spsph/core/Math.hpp>
#include <spsph/core/StressLayout.hpp>
#include <spsph/core/Types.hpp>

namespace spsph {

struct SymTensor {
  Real xx = 0, yy = 0, zz = 0, xy = 0, yz = 0, xz = 0;

  KOKKOS_INLINE_FUNCTION Real trace() const { return xx + yy + zz; }
  /// Mean stress p = I1 / 3.
  KOKKOS_INLINE_FUNCTION Real mean() const { return trace() / 3; }
  /// Deviatoric part s = sigma - (I1/3) I.
  KOKKOS_INLINE_FUNCTION SymTensor deviator() const {
    const Real p = mean();
    SymTensor s = *this;
    s.xx -= p;
    s.yy -= p;
    s.zz -= p;
    return s;
  }
  /// Double contraction a : b.
  KOKKOS_INLINE_FUNCTION Real contract(const SymTensor& b) const {
    return xx * b.xx + yy * b.yy + zz * b.zz + 2 * (xy * b.xy + yz * b.yz + xz * b.xz);
  }
  /// Second invariant of the deviator, J2 = s : s / 2.
  KOKKOS_INLINE_FUNCTION Real j2() const {
    const SymTensor s = deviator();
    return Real(0.5) * s.contract(s);
  }

  KOKKOS_INLINE_FUNCTION SymTensor& operator+=(const SymTensor& b) {
    xx += b.xx, yy += b.yy, zz += b.zz, xy += b.xy, yz += b.yz, xz += b.xz;
    return *this;
  }
  KOKKOS_INLINE_FUNCTION SymTensor& operator-=(const SymTensor& b) {
    xx -= b.xx, yy -= b.yy, zz -= b.zz, xy -= b.xy, yz -= b.yz, xz -= b.xz;
    return *this;
  }
  KOKKOS_INLINE_FUNCTION SymTensor& operator*=(Real a) {
    xx *= a, yy *= a, zz *= a, xy *= a, yz *= a, xz *= a;
    return *this;
  }
};

KOKKOS_INLINE_FUNCTION SymTensor operator+(SymTensor a, const SymTensor& b) { return a += b; }
KOKKOS_INLINE_FUNCTION SymTensor operator-(SymTensor a, const SymTensor& b) { return a -= b; }
KOKKOS_INLINE_FUNCTION SymTensor operator*(Real s, SymTensor a) { return a *= s; }
KOKKOS_INLINE_FUNCTION SymTensor operator*(SymTensor a, Real s) { return a *= s; }

KOKKOS_INLINE_FUNCTION SymTensor identity_tensor() {
  SymTensor t;
  t.xx = t.yy = t.zz = 1;
  return t;
}

/// Reads stress-point components (StressLayout<Dim> order) into a SymTensor.
template <int Dim, class View>
KOKKOS_INLINE_FUNCTION SymTensor load_stress(const View& stress, int i) {
  using L = StressLayout<Dim>;
  SymTensor s;
  s.xx = stress(i, L::xx);
  s.yy = stress(i, L::yy);
  s.zz = stress(i, L::zz);
  if constexpr (Dim >= 2) s.xy = stress(i, StressLayout<Dim>::xy);
  if constexpr (Dim == 3) {
    s.yz = stress(i, StressLayout<3>::yz);
    s.xz = stress(i, StressLayout<3>::xz);
  }
  return s;
}

/// Writes a SymTensor into stress-point components (components absent in Dim are dropped).
template <int Dim, class View>
KOKKOS_INLINE_FUNCTION void store_stress(const View& stress, int i, const SymTensor& s) {
  using L = StressLayout<Dim>;
  stress(i, L::xx) = s.xx;
  stress(i, L::yy) = s.yy;
  stress(i, L::zz) = s.zz;
  if constexpr (Dim >= 2) stress(i, StressLayout<Dim>::xy) = s.xy;
  if constexpr (Dim == 3) {
    stress(i, StressLayout<3>::yz) = s.yz;
    stress(i, StressLayout<3>::xz) = s.xz;
  }
}

}  // namespace spsph
