#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds pamtk and runs every test: C++ (GoogleTest), Python
# (pytest), the ParaView plugin (pvbatch), the examples, a clang-format check; then the core and
# VTK-adapter unit tests again in an AddressSanitizer + UBSan build (all but the long validations,
# label long, whose code paths the smaller tests run).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
"$here/scripts/build.sh" "$here/build"
(cd "$here/build" && ctest --output-on-failure -j "$(nproc)")

echo "== sanitizers (PAMTK_SANITIZE=ON): core and VTK-adapter unit tests (the long validations run above)"
# -O1 -g1 (line tables): ASan's recommended optimization, and about half the compile time of
# -O2 -g for CGAL's mesher (measured: 164 s against 327 s for one translation unit).
"$here/scripts/build.sh" "$here/build-sanitize" -DPAMTK_SANITIZE=ON -DPAMTK_WRAP_PYTHON=OFF \
  -DPAMTK_BUILD_PARAVIEW_PLUGIN=OFF -DPAMTK_BUILD_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
# VTK itself is not instrumented; its own allocations at exit are not ours to report.
(cd "$here/build-sanitize" && ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --output-on-failure -j "$(nproc)" -L "core|vtk" -LE long)
