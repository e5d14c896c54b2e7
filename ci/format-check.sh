#!/usr/bin/env bash
# Fails if any of spsph's C++ sources differs from .clang-format's style.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
command -v clang-format > /dev/null || { echo "format-check.sh: clang-format not installed (run ./ci/bootstrap.sh)" >&2; exit 2; }
mapfile -t files < <(git ls-files -- 'core/*' 'kernels/*' 'solver/*' 'io/*' 'apps/*' 'bench/*' 'tests/*' | grep -E '\.(hpp|cpp)$')
clang-format --dry-run -Werror "${files[@]}"
echo "format-check: ${#files[@]} files clean"
