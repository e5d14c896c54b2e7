#pragma once
// Basic scalar and container types shared by every layer of spsph.

#include <Kokkos_Core.hpp>

#include <cstdint>

namespace spsph {

/// Floating-point type of every physical quantity (SI units throughout).
using Real = double;

/// Small fixed-size vector usable on host and device (position, velocity, ...).
template <int Dim>
using Vec = Kokkos::Array<Real, Dim>;

/// The execution space spsph's driver runs on; chosen at configure time (SPSPH_BACKEND).
#if defined(SPSPH_BACKEND_CUDA)
using DefaultExecSpace = Kokkos::Cuda;
#elif defined(SPSPH_BACKEND_SERIAL)
using DefaultExecSpace = Kokkos::Serial;
#elif defined(SPSPH_BACKEND_OPENMP)
using DefaultExecSpace = Kokkos::OpenMP;
#else
using DefaultExecSpace = Kokkos::DefaultExecutionSpace;
#endif
using DefaultMemorySpace = DefaultExecSpace::memory_space;

/// Whether ExecSpace's threads run on the host (Serial, OpenMP), where kernels may choose
/// CPU-friendly forms (blocked fills without atomics, growable buffers); false on a GPU, also for
/// memory the host can reach (CUDA UVM).
template <class ExecSpace>
constexpr bool runs_on_host() {
  return Kokkos::SpaceAccessibility<ExecSpace, Kokkos::HostSpace>::accessible;
}

/// Per-particle fields in structure-of-arrays layout: component d of particle i is field(i, d) and
/// LayoutLeft keeps all x components contiguous, then all y components, ...
template <class MemorySpace>
using ScalarField = Kokkos::View<Real*, MemorySpace>;
template <int Dim, class MemorySpace>
using VectorField = Kokkos::View<Real* [Dim], Kokkos::LayoutLeft, MemorySpace>;
template <int N, class MemorySpace>
using ComponentField = Kokkos::View<Real* [N], Kokkos::LayoutLeft, MemorySpace>;
/// A field with a run-time number of components (what generic kernels take).
template <class MemorySpace>
using MultiField = Kokkos::View<Real**, Kokkos::LayoutLeft, MemorySpace>;
template <class MemorySpace>
using ConstMultiField = Kokkos::View<const Real**, Kokkos::LayoutLeft, MemorySpace>;
template <int Dim, class MemorySpace>
using TensorField = Kokkos::View<Real* [Dim][Dim], Kokkos::LayoutLeft, MemorySpace>;
template <class MemorySpace>
using IndexField = Kokkos::View<int*, MemorySpace>;
template <class MemorySpace>
using FlagField = Kokkos::View<std::uint32_t*, MemorySpace>;

}  // namespace spsph
