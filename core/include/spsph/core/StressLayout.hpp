#pragma once
// Which stress components a stress-point carries in each dimension, and where they are stored.
//
// 1D: uniaxial bar, xx plus the two lateral components (yy, zz) so that uniaxial-strain states and
//     3D yield criteria can be evaluated.
// 2D: plane strain with the four components (xx, yy, xy, zz) of Eqs. (4.47)-(4.50); zz is non-zero
//     under plane strain.
// 3D: the six independent components.
//
// Indices are enumerators, not static data members: passing those by reference (View::operator())
// would odr-use them, which CUDA device code cannot.

namespace spsph {

template <int Dim>
struct StressLayout;

template <>
struct StressLayout<1> {
  static constexpr int count = 3;
  enum : int { xx = 0, yy = 1, zz = 2 };
};

template <>
struct StressLayout<2> {
  static constexpr int count = 4;
  enum : int { xx = 0, yy = 1, xy = 2, zz = 3 };
};

template <>
struct StressLayout<3> {
  static constexpr int count = 6;
  enum : int { xx = 0, yy = 1, zz = 2, xy = 3, yz = 4, xz = 5 };
};

}  // namespace spsph
