"""Bioimpedance through the pamtk package: vtkBioimpedanceSolver in a VTK pipeline on a bar of
muscle between metal plates (Z against the series formula), user material values, the table
helpers, the potential picture, errors."""
import cmath
import math

import pytest
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkUnstructuredGrid
from vtkmodules.vtkCommonExecutionModel import vtkTrivialProducer
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter

from pamtk import bioimpedance, render
from pamtk.pamtkFilters import vtkBioimpedanceSolver

EPS0 = 8.8541878128e-12
L, W, H, PLATE = 120.0, 20.0, 20.0, 5.0  # mm


def bar(names=True):
    """[0, L] x [0, W] x [0, H] mm of 5 mm cubes as tets: muscle (1) between metal plates (2),
    electrode 0 at x = L, electrode 1 at x = 0."""
    image = vtkImageData()
    image.SetDimensions(int(L / 5) + 1, int(W / 5) + 1, int(H / 5) + 1)
    image.SetSpacing(5.0, 5.0, 5.0)
    material, electrode = vtkIntArray(), vtkIntArray()
    material.SetName("Material")
    electrode.SetName("ElectrodeId")
    for c in range(image.GetNumberOfCells()):
        i = c % int(L / 5)
        plate = i * 5.0 < PLATE or (i + 1) * 5.0 > L - PLATE
        material.InsertNextValue(2 if plate else 1)
        electrode.InsertNextValue((1 if i * 5.0 < PLATE else 0) if plate else -1)
    image.GetCellData().AddArray(material)
    image.GetCellData().AddArray(electrode)
    tets = vtkDataSetTriangleFilter()
    tets.SetInputData(image)
    tets.Update()
    grid = vtkUnstructuredGrid()
    grid.ShallowCopy(tets.GetOutput())
    if names:
        tissues = vtkStringArray()
        tissues.SetName("TissueNames")
        for n in ("Background", "Muscle", "Electrode Metal"):
            tissues.InsertNextValue(n)
        grid.GetFieldData().AddArray(tissues)
    return grid


def series(tissue, metal):
    area, length, plate = W * H * 1e-6, (L - 2 * PLATE) * 1e-3, PLATE * 1e-3
    return length / (tissue * area) + 2 * plate / (metal * area)


def test_user_values_give_the_series_impedance():
    sigma, eps_r, f = 0.4, 2000.0, 20e3
    w = 2 * math.pi * f * EPS0
    solver = bioimpedance.solve(bar(names=False), frequencies=(f,), properties={1: (sigma, eps_r), 2: (1e4, 1.0)})
    rows = bioimpedance.impedance_rows(solver)
    assert len(rows) == 1 and (rows[0]["plus"], rows[0]["minus"]) == (0, 1)
    z = complex(rows[0]["R"], rows[0]["X"])
    exact = series(complex(sigma, w * eps_r), complex(1e4, w))
    print("measured: Python bar Z = %s ohm for %s" % (z, exact))
    assert abs(z / exact - 1) < 1e-3
    assert rows[0]["phase"] == pytest.approx(math.degrees(cmath.phase(z)))
    assert "kHz" in bioimpedance.format_table(rows)


def test_in_vivo_muscle_along_the_bar():
    # Kangasmaa et al. 2025's values at their two frequencies (below 10 kHz, 1 MHz), held beyond
    # them, each interpolated linearly in log f between (100 kHz: halfway).
    assert bioimpedance.in_vivo_muscle(5e3) == pytest.approx((0.56, 0.13))
    assert bioimpedance.in_vivo_muscle(2e6) == pytest.approx((0.78, 0.65))
    assert bioimpedance.in_vivo_muscle(100e3) == pytest.approx((0.67, 0.39))
    # The bar with its fibres along it: Z is the series of the muscle's admittivity along the
    # fibres (the published value, the permittivity Gabriel's times the same ratio) and the plates.
    f = 50e3
    properties, anisotropy, (along, across) = bioimpedance.in_vivo_muscle_model(f, [1])
    assert anisotropy == {1: pytest.approx(along / across)}
    properties[2] = (1e4, 1.0)
    grid = bar()
    fibres = vtkDoubleArray()
    fibres.SetName("FibreDirection")
    fibres.SetNumberOfComponents(3)
    for c in range(grid.GetNumberOfCells()):
        fibres.InsertNextTuple3(1.0, 0.0, 0.0)
    grid.GetCellData().AddArray(fibres)
    rows = bioimpedance.impedance_rows(bioimpedance.solve(grid, frequencies=(f,), properties=properties,
                                                          anisotropy=anisotropy))
    w = 2 * math.pi * f * EPS0
    eps_r = vtkBioimpedanceSolver.GetTissueRelativePermittivity("Muscle", f)
    exact = series(complex(along, w * eps_r * along / across), complex(1e4, w))
    z = complex(rows[0]["R"], rows[0]["X"])
    print("measured: in vivo muscle along the bar Z = %s ohm for %s" % (z, exact))
    assert abs(z / exact - 1) < 1e-3


def test_complete_electrode_model_adds_the_contact_impedance():
    # z on both plates, whose boundary (end face and rims) is twice the cross-section A.
    plain = bioimpedance.impedance_rows(bioimpedance.solve(bar()))[0]
    rows = bioimpedance.impedance_rows(bioimpedance.solve(bar(), contact_impedance={0: 1e-3, 1: 3e-3}))
    added = rows[0]["R"] - plain["R"]
    expected = (1e-3 + 3e-3) / (2 * W * H * 1e-6)
    print("measured: contact impedances add %.3f ohm (expected %.3f)" % (added, expected))
    assert added == pytest.approx(expected, rel=1e-3)


def test_gabriel_muscle_sweep_in_a_pipeline(tmp_path):
    # A VTK pipeline: producer -> solver; three frequencies; |Z| falls and the fields are there.
    producer = vtkTrivialProducer()
    producer.SetOutput(bar())
    solver = vtkBioimpedanceSolver()
    solver.SetInputConnection(producer.GetOutputPort())
    solver.RemoveAllFrequencies()
    for f in (5e3, 50e3, 500e3):
        solver.AddFrequency(f)
    solver.Update()
    rows = bioimpedance.impedance_rows(solver)
    magnitudes = [r["magnitude"] for r in rows]
    assert magnitudes[0] > magnitudes[1] > magnitudes[2]
    # 50 kHz muscle: phase about -4.6 deg in the muscle part (the plates are resistive).
    assert -5.0 < rows[1]["phase"] < -4.0
    out = solver.GetOutput()
    # The first frequency builds the multigrid and solves by GMRES-PRESB; the others reuse it
    # with COCG, or rebuild it (then GMRES-PRESB again); SolverMethod COCG forces COCG, same Z.
    methods = out.GetFieldData().GetArray("SolverMethod")
    assert methods.GetValue(0) == vtkBioimpedanceSolver.PRESB_GMRES
    solver.SetSolverMethod(vtkBioimpedanceSolver.COCG)
    solver.Update()
    assert all(solver.GetOutput().GetFieldData().GetArray("SolverMethod").GetValue(k) == vtkBioimpedanceSolver.COCG
               for k in range(3))
    for a, b in zip(rows, bioimpedance.impedance_rows(solver)):
        assert complex(a["R"], a["X"]) == pytest.approx(complex(b["R"], b["X"]), rel=1e-8)
    solver.SetSolverMethod(vtkBioimpedanceSolver.PRESB_GMRES)
    solver.Update()
    out = solver.GetOutput()
    assert out.GetPointData().GetArray("Potential").GetNumberOfComponents() == 2
    assert out.GetCellData().GetArray("CurrentDensity").GetNumberOfComponents() == 3
    lines = render.plot_potential_cut(out, str(tmp_path / "cut.png"), normal=(0.0, 0.0, 1.0),
                                      origin=(0.0, 0.0, 10.0), seeds=10)
    assert (tmp_path / "cut.png").stat().st_size > 10000 and lines > 0


def test_bad_input_raises():
    grid = bar()
    grid.GetCellData().RemoveArray("Material")
    with pytest.raises(RuntimeError):
        bioimpedance.solve(grid)
    unknown = bar()
    unknown.GetFieldData().GetAbstractArray("TissueNames").SetValue(1, "Unobtainium")
    with pytest.raises(RuntimeError):
        bioimpedance.solve(unknown)
    with pytest.raises(RuntimeError):
        bioimpedance.solve(bar(), measuring_pairs=((0, 7),))
