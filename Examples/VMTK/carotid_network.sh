#!/bin/sh
# pamtk in VMTK pipes, as a VMTK user types them: VMTK's carotid surface (open ends) -> pamtk's
# Voronoi centerlines -> the vascular graph -> VMTK's ARCH network file; then the graph's 1D mesh
# and the 1D blood flow, from pamtk's own command.
#
# Needs VMTK's Python layer (`vmtk` on PATH, its package on PYTHONPATH) and pamtk installed
# (pamtk-vmtk.pth in a site directory, the pamtk<name> commands on PATH). Usage:
#   carotid_network.sh SURFACE.stl OUTPUT_DIR
set -eu
surface=$(readlink -f "${1:?usage: carotid_network.sh SURFACE.stl OUTPUT_DIR}")
output=${2:?usage: carotid_network.sh SURFACE.stl OUTPUT_DIR}
mkdir -p "$output"
cd "$output"

# Seeds from the open profiles (the largest the inlet): nothing to pick, the pipe runs unattended.
vmtk vmtksurfacereader -ifile "$surface" \
  --pipe pamtkvoronoicenterlines -resamplingstep 0.5 -ofile centerlines.vtp \
  --pipe pamtkcenterlinegraph -ofile graph.vtp -nodesfile nodes.vtp \
  --pipe vmtknetworkwriter -f arch -ofile network.xml

# The graph's 1D mesh and its 1D flow at a constant inlet flow of 6 mL/s (resistance outlets).
pamtkcenterlinegraph -ifile centerlines.vtp \
  --pipe pamtkcenterlinegraphmesher -spacing 1.0 \
  --pipe pamtknetworkhemodynamics -inletflow 6e-6 -ofile flow.vtp -probesfile probes.csv

echo "wrote centerlines.vtp, graph.vtp, nodes.vtp, network.xml (VMTK's ARCH), flow.vtp, probes.csv in $(pwd)"
