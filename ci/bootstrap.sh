#!/usr/bin/env bash
# Installs everything spsph needs on a fresh Debian 12 machine, from Debian's packages only.
#
#   ci/bootstrap.sh            Debian packages + Kokkos 3.4.1 (Serial+OpenMP)
#   ci/bootstrap.sh --cuda     ... and a second Kokkos 3.4.1 (CUDA+OpenMP, sm_80) patched for CUDA 13
#   ci/bootstrap.sh --with-paraview   ... and ParaView 5.11 (pvpython), xvfb and xauth: the test that
#                              opens output.xmf in ParaView (app.paraview_reads_xdmf) runs instead of
#                              being skipped (about 1 GB installed)
#
# Kokkos comes from Debian's `trilinos` 13.2.0 source package (Debian ships no usable Kokkos binary:
# libtrilinos-kokkos-dev is Serial-only). Prefixes are cached under $SPSPH_DEPS (default
# ~/.cache/spsph); a second run only checks stamps and takes seconds.
# An already-installed Kokkos is honoured: set Kokkos_ROOT (OpenMP build) and/or
# SPSPH_KOKKOS_CUDA_ROOT (CUDA build) and nothing is built.
#
# Prints, as its last lines, `KOKKOS_OPENMP_ROOT=...` (and `KOKKOS_CUDA_ROOT=...`) for the callers.
set -euo pipefail

want_cuda=0
want_paraview=0
for arg in "$@"; do
  case "$arg" in
    --cuda) want_cuda=1 ;;
    --with-paraview) want_paraview=1 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "bootstrap.sh: unknown option '$arg' (expected --cuda or --with-paraview)" >&2; exit 2 ;;
  esac
done

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
deps=${SPSPH_DEPS:-$HOME/.cache/spsph}
jobs=${SPSPH_JOBS:-$(nproc)}
kokkos_version=3.4.1
mkdir -p "$deps"
log() { printf '[bootstrap] %s\n' "$*" >&2; }

sudo_if_needed() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

# --- 1. Debian packages -----------------------------------------------------------------------------
packages=(g++ cmake make pkg-config libeigen3-dev libhdf5-dev hdf5-tools libgtest-dev libgmock-dev
  googletest libbenchmark-dev libtomlplusplus-dev libcli11-dev libspdlog-dev libfmt-dev clang-format
  libcairo2-dev fonts-dejavu-core nlohmann-json3-dev dpkg-dev xz-utils python3-matplotlib python3-h5py
  python3-numpy)
# pvpython is in python3-paraview (only recommended by paraview, and recommends are not installed).
if [ "$want_paraview" -eq 1 ]; then packages+=(paraview python3-paraview xvfb xauth); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
apt_updated=0
apt_update_once() {
  [ "$apt_updated" -eq 1 ] && return 0
  sudo_if_needed apt-get update -qq
  apt_updated=1
}
if [ "${#missing[@]}" -gt 0 ]; then
  log "installing Debian packages: ${missing[*]}"
  apt_update_once
  sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

# --- 2. Kokkos source (Debian's trilinos 13.2.0 source package) -------------------------------------
kokkos_src="$deps/src/kokkos-$kokkos_version"
fetch_kokkos_source() {
  [ -f "$kokkos_src/CMakeLists.txt" ] && return 0
  mkdir -p "$deps/src/apt"
  local tarball
  tarball=$(ls "$deps"/src/apt/trilinos_13.2.0*.orig.tar.* 2>/dev/null | head -n 1 || true)
  if [ -z "$tarball" ]; then
    # A deb-src twin of the machine's own apt sources (no host name is written here: it is derived).
    local srcfile=/etc/apt/sources.list.d/spsph-deb-src.sources
    if ! grep -rqsE '^(Types:.*deb-src|deb-src )' /etc/apt/sources.list /etc/apt/sources.list.d/; then
      log "adding deb-src entries derived from the existing apt sources"
      local tmp
      tmp=$(mktemp)
      if [ -f /etc/apt/sources.list.d/debian.sources ]; then
        sed -E 's/^Types:[[:space:]]*deb([[:space:]]|$)/Types: deb-src\1/' /etc/apt/sources.list.d/debian.sources > "$tmp"
        sudo_if_needed cp "$tmp" "$srcfile"
      elif [ -f /etc/apt/sources.list ]; then
        grep -E '^deb ' /etc/apt/sources.list | sed -E 's/^deb /deb-src /' > "$tmp"
        sudo_if_needed cp "$tmp" /etc/apt/sources.list.d/spsph-deb-src.list
      else
        echo "bootstrap.sh: no apt sources found to derive deb-src entries from" >&2; exit 1
      fi
      rm -f "$tmp"
      apt_updated=0
    fi
    apt_update_once
    # apt-get source takes an exact version (no wildcard): look up the 13.2.0 revision on offer.
    local version
    version=$(apt-cache showsrc trilinos 2>/dev/null | awk '$1 == "Version:" && $2 ~ /^13\.2\.0/ && !found {print $2; found = 1}')
    [ -n "$version" ] ||
      { echo "bootstrap.sh: the apt sources offer no trilinos 13.2.0 source package (apt-cache showsrc trilinos)" >&2; exit 1; }
    log "downloading Debian source package trilinos $version"
    # As root, apt cannot drop to its sandbox user in a directory that user cannot write (it warns
    # and downloads unsandboxed anyway): ask for the unsandboxed download directly.
    local sandbox=()
    [ "$(id -u)" -eq 0 ] && sandbox=(-o APT::Sandbox::User=root)
    (cd "$deps/src/apt" && apt-get source --download-only -qq "${sandbox[@]}" "trilinos=$version" >&2)
    tarball=$(ls "$deps"/src/apt/trilinos_13.2.0*.orig.tar.* 2>/dev/null | head -n 1 || true)
    [ -n "$tarball" ] || { echo "bootstrap.sh: trilinos 13.2.0 source tarball not found after apt-get source" >&2; exit 1; }
  fi
  log "extracting packages/kokkos from $(basename "$tarball")"
  local x
  x=$(mktemp -d "$deps/src/extract.XXXXXX")
  tar -xf "$tarball" -C "$x" --wildcards '*/packages/kokkos/*'
  local top
  top=$(find "$x" -maxdepth 3 -type d -path '*/packages/kokkos' | head -n 1)
  [ -f "$top/CMakeLists.txt" ] || { echo "bootstrap.sh: packages/kokkos not found in $tarball" >&2; exit 1; }
  rm -rf "$kokkos_src"
  mv "$top" "$kokkos_src"
  rm -rf "$x"
}

# build_kokkos PREFIX SRC [cmake args...]
build_kokkos() {
  local prefix=$1 src=$2
  shift 2
  local bdir="$deps/build/$(basename "$prefix")"
  rm -rf "$bdir" "$prefix"
  cmake -S "$src" -B "$bdir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_STANDARD=17 \
    -DCMAKE_INSTALL_PREFIX="$prefix" -DKokkos_ENABLE_SERIAL=ON -DKokkos_ENABLE_OPENMP=ON \
    -DKokkos_ENABLE_TESTS=OFF -DKokkos_ENABLE_EXAMPLES=OFF "$@" >&2
  cmake --build "$bdir" -j "$jobs" >&2
  cmake --install "$bdir" >&2
  rm -rf "$bdir"
}

stamp_ok() { [ -f "$1/.spsph-stamp" ] && [ "$(cat "$1/.spsph-stamp")" = "$2" ]; }

# Stamps carry a hash of the Kokkos recipe (this script from section 2 on) and the patches, so a
# changed recipe rebuilds and a changed package list does not.
shopt -s nullglob
patch_files=("$here"/patches/kokkos-3.4.1-*.patch)
shopt -u nullglob
recipe_hash=$({ sed -n '/^# --- 2\. Kokkos source/,$p' "$0"; cat "${patch_files[@]}"; } | sha256sum | cut -c1-16)

# --- 3. Kokkos Serial+OpenMP --------------------------------------------------------------------------
if [ -n "${Kokkos_ROOT:-}" ]; then
  [ -n "$(find "$Kokkos_ROOT" -name KokkosConfig.cmake -print -quit 2>/dev/null)" ] ||
    { echo "bootstrap.sh: Kokkos_ROOT=$Kokkos_ROOT holds no KokkosConfig.cmake" >&2; exit 1; }
  log "using the Kokkos given by Kokkos_ROOT=$Kokkos_ROOT"
  openmp_root=$Kokkos_ROOT
else
  openmp_root="$deps/kokkos-$kokkos_version-openmp"
  if stamp_ok "$openmp_root" "openmp-$recipe_hash"; then
    log "Kokkos (Serial+OpenMP) up to date in $openmp_root"
  else
    fetch_kokkos_source
    log "building Kokkos $kokkos_version (Serial+OpenMP) into $openmp_root"
    build_kokkos "$openmp_root" "$kokkos_src"
    echo "openmp-$recipe_hash" > "$openmp_root/.spsph-stamp"
  fi
fi

# --- 4. Kokkos CUDA+OpenMP (compile-only porting check here; runs on sm_80/sm_90 devices) -----------
cuda_root=""
if [ "$want_cuda" -eq 1 ]; then
  if [ -n "${SPSPH_KOKKOS_CUDA_ROOT:-}" ]; then
    cuda_root=$SPSPH_KOKKOS_CUDA_ROOT
    log "using the CUDA Kokkos given by SPSPH_KOKKOS_CUDA_ROOT=$cuda_root"
  else
    nvcc=$(command -v nvcc || echo /usr/local/cuda/bin/nvcc)
    [ -x "$nvcc" ] || { echo "bootstrap.sh: --cuda needs nvcc (not on PATH nor in /usr/local/cuda/bin)" >&2; exit 1; }
    cuda_arch=${SPSPH_CUDA_ARCH:-AMPERE80}
    cuda_root="$deps/kokkos-$kokkos_version-cuda-$cuda_arch"
    if stamp_ok "$cuda_root" "cuda-$recipe_hash"; then
      log "Kokkos (CUDA+OpenMP) up to date in $cuda_root"
    else
      fetch_kokkos_source
      cuda_src="$deps/src/kokkos-$kokkos_version-cuda13"
      rm -rf "$cuda_src"
      cp -a "$kokkos_src" "$cuda_src"
      for p in "${patch_files[@]}"; do
        log "applying $(basename "$p")"
        patch -d "$cuda_src" -p1 --forward --quiet < "$p"
      done
      log "building Kokkos $kokkos_version (CUDA $cuda_arch + OpenMP) into $cuda_root"
      PATH="$(dirname "$nvcc"):$PATH" build_kokkos "$cuda_root" "$cuda_src" \
        -DCMAKE_CXX_COMPILER="$cuda_src/bin/nvcc_wrapper" -DKokkos_ENABLE_CUDA=ON \
        -DKokkos_ENABLE_CUDA_LAMBDA=ON -DKokkos_ARCH_"$cuda_arch"=ON
      # nvcc_wrapper is installed with the patched default arch; consumers use it as their compiler.
      echo "cuda-$recipe_hash" > "$cuda_root/.spsph-stamp"
      rm -rf "$cuda_src"
    fi
  fi
fi

echo "KOKKOS_OPENMP_ROOT=$openmp_root"
[ -n "$cuda_root" ] && echo "KOKKOS_CUDA_ROOT=$cuda_root"
exit 0
