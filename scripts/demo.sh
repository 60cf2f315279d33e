#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds pamtk and runs the main job (`pamtk demo`) on the
# embedded default data. Results and pictures go to OUTPUT_DIR (default: pamtk-demo).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
"$here/scripts/build.sh" "$here/build"
"$here/build/bin/pamtk" demo --output "${1:-pamtk-demo}"
