"""The hand-to-foot bioimpedance of an ICRP 110 phantom through pamtk's Python API: the body chain
(pamtk.anatomy.body_chain: the phantom's skin replaced by the paper's 1.5 mm prism layer, four
10 mm electrodes at the reader's landmarks), then vtkBioimpedanceSolver with Gabriel's isotropic
tissues and with the in vivo anisotropic muscle of Kangasmaa et al. 2025 along the limbs. Prints
R, X and the phase; writes the solved mesh (.vtu). From your own copy of the ICRP data (pamtk
ships none).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/icrp_bioimpedance.py \\
        ICRP_DIR [--phantom AM|AF] [--frequency HZ] [--cell-size MM --facet-size MM --facet-distance MM] \\
        [--output DIR]

The default sizes (10, 10, 1.2 mm) are the paper's density (about 3.4M tets for AM, a few
minutes on 2 cores); 16, 12, 3 is a quick look.
"""
import argparse
import os

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

from pamtk import anatomy, bioimpedance

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("icrp", help="the ICRP data folder (e.g. ICRPdata/ as unpacked)")
parser.add_argument("--phantom", choices=("AM", "AF"), default="AM")
parser.add_argument("--frequency", type=float, default=50e3, help="[Hz] (default 50 kHz)")
parser.add_argument("--cell-size", type=float, default=10.0)
parser.add_argument("--facet-size", type=float, default=10.0)
parser.add_argument("--facet-distance", type=float, default=1.2)
parser.add_argument("--output", default="icrp-bioimpedance")
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)

chain = anatomy.body_chain(args.icrp, args.phantom, cell_size=args.cell_size, facet_size=args.facet_size,
                           facet_distance=args.facet_distance)
mesh = chain["layered"]
print("%s: %d tets with the skin layer and electrodes (0 right hand, 1 right foot, 2 right wrist, 3 right ankle)"
      % (args.phantom, mesh.GetNumberOfCells()))

# Current hand -> foot, voltage wrist - ankle; first Gabriel et al. 1996's isotropic tissues.
isotropic = bioimpedance.solve(mesh, frequencies=(args.frequency,), current_pair=(0, 1), measuring_pairs=((2, 3),))
row = bioimpedance.impedance_rows(isotropic)[0]
print("isotropic tissues:     R %.1f ohm, X %.1f ohm, phase %.2f deg" % (row["R"], row["X"], row["phase"]))

# Then muscle along and across fibres that follow the limbs (from the reader's joint landmarks).
muscle = [chain["names"].index("Muscle")]
bioimpedance.limb_fibres(mesh, chain["landmarks"], muscle)
_, solved, (along, across) = next(bioimpedance.in_vivo_solves(mesh, (args.frequency,), muscle, current_pair=(0, 1),
                                                               measuring_pairs=((2, 3),)))
row = bioimpedance.impedance_rows(solved)[0]
print("in vivo muscle (%.3f S/m along, %.3f across): R %.1f ohm, X %.1f ohm, phase %.2f deg"
      % (along, across, row["R"], row["X"], row["phase"]))

writer = vtkXMLUnstructuredGridWriter()
writer.SetInputData(solved.GetOutput())
writer.SetFileName(os.path.join(args.output, args.phantom + "_bioimpedance.vtu"))
writer.Write()
print("wrote %s_bioimpedance.vtu (Potential, CurrentDensity, FibreDirection) in %s" % (args.phantom, args.output))
