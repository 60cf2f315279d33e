#!/usr/bin/env bash
# Builds a CMake prefix in which Debian's ParaView 5.11 development files are complete:
# paraview-dev's exported targets name files that python3-paraview ships (pvpython,
# vtkmodules/*.so, hierarchy files), but python3-paraview conflicts with python3-vtk9. So the
# package is unpacked (not installed) and a prefix of links to /usr plus the unpacked files is
# made; cmake/paraview-5.11 is copied, since CMake resolves a linked prefix back to /usr.
# Usage: paraview-prefix.sh DEPS_DIR   (creates DEPS_DIR/paraview-prefix; safe to rerun)
set -euo pipefail
deps=$(realpath -m "$1")
prefix="$deps/paraview-prefix"
stamp="$prefix/.complete"
[ -f "$stamp" ] && exit 0

mkdir -p "$deps"
unpacked="$deps/python3-paraview"
if [ ! -d "$unpacked/usr" ]; then
  rm -rf "$deps/download" && mkdir -p "$deps/download"
  (cd "$deps/download" && apt-get download python3-paraview 2>/dev/null ||
    { apt-get update -q && apt-get download python3-paraview; })
  dpkg-deb -x "$deps"/download/python3-paraview_*.deb "$unpacked"
  rm -rf "$deps/download"
fi

arch=x86_64-linux-gnu
rm -rf "$prefix"
mkdir -p "$prefix/bin" "$prefix/lib/$arch/cmake" "$prefix/lib/$arch/vtk" "$prefix/lib/python3"
ln -s /usr/include "$prefix/include"
ln -s /usr/share "$prefix/share"
for f in /usr/bin/* "$unpacked"/usr/bin/*; do ln -sf "$f" "$prefix/bin/"; done
for f in /usr/lib/$arch/*; do
  case "$(basename "$f")" in cmake|vtk) ;; *) ln -s "$f" "$prefix/lib/$arch/" ;; esac
done
for f in /usr/lib/$arch/cmake/*; do
  [ "$(basename "$f")" = paraview-5.11 ] || ln -s "$f" "$prefix/lib/$arch/cmake/"
done
cp -r /usr/lib/$arch/cmake/paraview-5.11 "$prefix/lib/$arch/cmake/"
cp -rs /usr/lib/$arch/vtk/. "$unpacked"/usr/lib/$arch/vtk/. "$prefix/lib/$arch/vtk/"
ln -s "$unpacked/usr/lib/python3/dist-packages" "$prefix/lib/python3/dist-packages"
touch "$stamp"
