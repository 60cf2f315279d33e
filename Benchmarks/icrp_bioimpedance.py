"""Hand-to-foot bioimpedance of the ICRP 110 adult phantoms, 5 kHz .. 1 MHz (issue 15, item 4):
current right hand -> right foot, voltage right wrist - right ankle, on the body chain at the
paper's density (pamtk.anatomy.body_chain's defaults: the phantom's skin out, the 1.5 mm prism
skin layer, 10 mm electrodes), with two muscle models:

- isotropic: every tissue Gabriel et al. 1996 (one sweep, warm-started);
- in vivo anisotropic: muscle along and across the fibres as Kangasmaa, Laakso & Schmid 2025
  measured it in vivo (pamtk.bioimpedance.in_vivo_muscle), fibres along the limbs
  (pamtk.bioimpedance.limb_fibres), the other tissues Gabriel's (one solve per frequency).

At 50 kHz also the voltage drop per body segment for both: the potential probed at the
reader's RightWrist, RightShoulder, HipJointRight and RightAnkle landmarks (arm: wrist -
shoulder, trunk: shoulder - hip, leg: hip - ankle).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Benchmarks/icrp_bioimpedance.py \\
        ICRP_DIR AM|AF [--mesh FILE.vtu] [--frequencies F ...] [--tolerance T] [--keep-skin]

ICRP_DIR: as `pamtk body --icrp` takes it (e.g. build/Testing/Temporary/icrp110/ICRPdata).
--mesh: write the layered mesh there, or read it when it exists (the landmarks are re-read from
the phantom, which takes a second). --keep-skin: ICRP's own one-voxel skin meshed instead of the
prism layer (a 0.1 mm layer carries the electrodes).
"""
import os
import resource
import sys
import time

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkProbeFilter
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter
from vtkmodules.util import numpy_support

from pamtk import anatomy, bioimpedance, meshing

FREQUENCIES = (5e3, 10e3, 20e3, 50e3, 100e3, 200e3, 500e3, 1e6)


def peak_gb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0 ** 2


def option(name, default=None, count=1):
    if name not in sys.argv:
        return default
    k = sys.argv.index(name)
    values = []
    for a in sys.argv[k + 1:]:
        if a.startswith("--") or len(values) == count:
            break
        values.append(a)
    return values if count > 1 else values[0]


def segment_drops(solver, landmarks, current):
    """R of arm, trunk and leg [ohm] from the potential (real part) at the joint landmarks."""
    names = ("RightWrist", "RightShoulder", "HipJointRight", "RightAnkle")
    points = vtkPoints()
    for name in names:
        points.InsertNextPoint(landmarks[name])
    probe_input = vtkPolyData()
    probe_input.SetPoints(points)
    probe = vtkProbeFilter()
    probe.SetInputData(probe_input)
    probe.SetSourceData(solver.GetOutput())
    probe.Update()
    u = probe.GetOutput().GetPointData().GetArray("Potential")
    valid = numpy_support.vtk_to_numpy(probe.GetOutput().GetPointData().GetArray("vtkValidPointMask"))
    if not valid.all():
        raise RuntimeError("a joint landmark is outside the mesh: %s" % [n for n, v in zip(names, valid) if not v])
    real = [u.GetComponent(k, 0) for k in range(4)]
    return [(real[k] - real[k + 1]) / current for k in range(3)]


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    folder, phantom = args[0], args[1]
    frequencies = tuple(float(f) for f in option("--frequencies", FREQUENCIES, count=len(FREQUENCIES)))
    tolerance = float(option("--tolerance", 1e-8))
    path = option("--mesh")
    if "--keep-skin" in sys.argv and path and os.path.exists(path):
        sys.exit("--keep-skin meshes the phantom: give a --mesh file that does not exist yet")
    start = time.time()
    if path and os.path.exists(path):
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(path)
        reader.Update()
        grid = reader.GetOutput()
        where = anatomy.read_body(folder, phantom)[1]
        names = grid.GetFieldData().GetAbstractArray("TissueNames")
        names = [names.GetValue(k) for k in range(names.GetNumberOfValues())]
        print("%s: read %s, %d cells" % (phantom, path, grid.GetNumberOfCells()))
    else:
        keep = "--keep-skin" in sys.argv
        chain = anatomy.body_chain(folder, phantom, keep_skin=keep, skin_thickness=0.1 if keep else 1.5)
        grid, names = chain["layered"], chain["names"]
        where = meshing.landmarks(chain["landmarks"])
        print("%s: body chain (paper's density) %.0f s: %d tets in the volume mesh, %d cells with the layer"
              % (phantom, time.time() - start, chain["mesh"].GetNumberOfCells(), grid.GetNumberOfCells()))
        if path:
            writer = vtkXMLUnstructuredGridWriter()
            writer.SetInputData(grid)
            writer.SetFileName(path)
            writer.SetDataModeToAppended()
            writer.SetCompressorTypeToNone()
            writer.Write()
    muscle = [names.index("Muscle")]
    bioimpedance.limb_fibres(grid, where, muscle)
    current = 1e-3
    pairs = ((2, 3),)

    start = time.time()
    solver = bioimpedance.solve(grid, frequencies=frequencies, measuring_pairs=pairs, tolerance=tolerance,
                                field_frequency=min(range(len(frequencies)), key=lambda k: abs(frequencies[k] - 50e3)))
    isotropic = bioimpedance.impedance_rows(solver)
    iso_seconds = time.time() - start
    iso_drops = segment_drops(solver, where, current) if 50e3 in frequencies else None
    del solver

    in_vivo, vivo_drops, vivo_seconds = [], None, 0.0
    start = time.time()
    for f, s, (along, across) in bioimpedance.in_vivo_solves(grid, frequencies, muscle, measuring_pairs=pairs,
                                                             tolerance=tolerance):
        vivo_seconds += time.time() - start
        row = bioimpedance.impedance_rows(s)[0]
        row.update(along=along, across=across)
        in_vivo.append(row)
        if f == 50e3:
            vivo_drops = segment_drops(s, where, current)
        del s
        start = time.time()

    print("%s hand -> foot, wrist - ankle; tolerance %g; isotropic sweep %.0f s, in vivo solves %.0f s; peak %.2f GB"
          % (phantom, tolerance, iso_seconds, vivo_seconds, peak_gb()))
    print("| f | isotropic R | Xc | phase | iterations | in vivo muscle along / across [S/m] | R | Xc | phase | iterations |")
    print("|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|")
    for a, b in zip(isotropic, in_vivo):
        print("| %g kHz | %.1f | %.1f | %.2f | %d | %.3f / %.3f | %.1f | %.1f | %.2f | %d |"
              % (a["frequency"] / 1e3, a["R"], -a["X"], -a["phase"], a["iterations"], b["along"], b["across"],
                 b["R"], -b["X"], -b["phase"], b["iterations"]))
    for label, drops, rows in (("isotropic", iso_drops, isotropic), ("in vivo", vivo_drops, in_vivo)):
        if drops:
            r50 = [r for r in rows if r["frequency"] == 50e3][0]["R"]
            print("50 kHz segments, %s: arm %.1f ohm (%.1f%%), trunk %.1f ohm (%.1f%%), leg %.1f ohm (%.1f%%) "
                  "of R %.1f ohm" % ((label,) + sum(((d, 100.0 * d / r50) for d in drops), ()) + (r50,)))


if __name__ == "__main__":
    main()
