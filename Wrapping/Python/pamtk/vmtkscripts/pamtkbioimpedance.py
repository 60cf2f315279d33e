"""pamtkbioimpedance: vtkBioimpedanceSolver, complex P1 finite elements for div(C grad U) = 0 on a
tetrahedral body with electrodes: the impedance of four-electrode schemes over a frequency sweep,
and the potential and current density of one frequency. Under mpirun every rank runs the pipe."""
import pamtk

from . import _script

_F = pamtk.vtkBioimpedanceSolver


def _per_id(remove, set_value, what):
    """apply for (id, value) pairs given as floats: RemoveAll..., then Set...(int id, value)."""
    def apply(f, values):
        getattr(f, remove)()
        for key, value in _script.groups(values, 2):
            if key != int(key):
                raise ValueError("%s %g is not an integer" % (what, key))
            getattr(f, set_value)(int(key), value)
    return apply


class pamtkBioimpedance(_script.FilterScript):
    ScriptName = "pamtkbioimpedance"
    ScriptDoc = ("bioimpedance of a tetrahedral body with electrodes (vtkBioimpedanceSolver): Gabriel's "
                 "Cole-Cole tissues (or a table), +-I0/S on the current pair, the impedance of each "
                 "measuring pair per frequency; GMRES-PRESB or COCG on hypre's multigrid")
    Filter = "vtkBioimpedanceSolver"
    Inputs = (
        _script.Data("Mesh", "i", "vtkUnstructuredGrid", "the input tetrahedra, cell data Material and "
                     "ElectrodeId (e.g. pamtksurfacelayer's)", io="pamtkmeshreader"),
        _script.Data("MaterialProperties", "properties", "vtkTable", "optional user values: columns "
                     "Material, Conductivity [S/m], RelativePermittivity", port=1, io="pamtktablereader",
                     required=False),
        _script.Data("ElectrodeFaces", "electrodefaces", "vtkPolyData", "optional electrode faces: "
                     "boundary triangles of the mesh with cell data ElectrodeId", port=2,
                     io="vmtksurfacereader", required=False),
    )
    Options = (
        _script.Option("Frequencies", "frequencies", "float", "the frequencies [Hz] (several: a sweep)",
                       length=-1, default=[50e3], apply=_script.adder("RemoveAllFrequencies", "AddFrequency")),
        _script.Option("SourceElectrode", "source", "int", "the electrode the current enters by", range="(0,)"),
        _script.Option("SinkElectrode", "sink", "int", "the electrode the current leaves by", range="(0,)"),
        _script.Option("Current", "current", "float", "the current I0 [A]", range="(0.0,)"),
        _script.Option("MeasuringPairs", "measuringpairs", "int", "voltage pairs, plus minus each (none: the "
                       "current pair)", length=-1, default=[], multiple=2,
                       apply=_script.adder("RemoveAllMeasuringPairs", "AddMeasuringPair", 2)),
        _script.Option("ContactImpedance", "contactimpedance", "float", "contact impedance of every electrode "
                       "[ohm m^2] for the complete electrode model (0: off)", range="(0.0,)"),
        _script.Option("ElectrodeContactImpedances", "electrodecontactimpedances", "float", "per electrode: "
                       "id and contact impedance [ohm m^2] each", length=-1, default=[], multiple=2,
                       apply=_per_id("RemoveAllElectrodeContactImpedances", "SetElectrodeContactImpedance",
                                     "electrode")),
        _script.Option("MaterialAnisotropies", "anisotropy", "float", "per material: label and longitudinal / "
                       "transverse conductivity ratio each (along cell data FibreDirection)", length=-1,
                       default=[], multiple=2,
                       apply=_per_id("RemoveAllMaterialAnisotropies", "SetMaterialAnisotropy", "material")),
        _script.Option("GroundPointId", "groundpoint", "int", "the point held at U = 0 (-1: the vertex "
                       "farthest from the electrodes)", range="(-1,)"),
        _script.Option("LengthUnit", "lengthunit", "float", "metres per mesh unit (0.001: mm)", range="(1e-12,1e12)"),
        _script.Choice("SolverMethod", "method", "the Krylov method: presb (GMRES with PRESB where it "
                       "applies, else COCG) or cocg", {"presb": _F.PRESB_GMRES, "cocg": _F.COCG}),
        _script.Option("Tolerance", "tolerance", "float", "relative residual at which the iteration stops",
                       range="(1e-16,1e-2)"),
        _script.Option("MaxIterations", "maxiterations", "int", "Krylov iteration limit (more is an error)",
                       range="(1,100000)"),
        _script.Option("FieldFrequencyIndex", "fieldfrequency", "int", "which frequency's potential and "
                       "current density go to the mesh", range="(0,)"),
        _script.Option("FrequencyGroups", "frequencygroups", "int", "under MPI: groups of ranks, each "
                       "solving its block of the frequencies", range="(1,)"),
        _script.Option("Distributed", "distributed", "bool", "under MPI: the ranks solve together (on) or "
                       "each rank its own input (off)"),
        _script.Choice("PartitionMethod", "partition", "how the points are split among the ranks: "
                       "bisection (coordinates) or metis", {"bisection": _F.COORDINATE_BISECTION,
                                                            "metis": _F.METIS}),
    )
    Outputs = (
        _script.Data("Mesh", "o", "vtkUnstructuredGrid", "the mesh with point data Potential and cell data "
                     "CurrentDensity, Conductivity of the field frequency; field data Impedance",
                     io="pamtkmeshwriter"),
        _script.Data("Impedance", "impedance", "vtkTable", "one row per frequency and pair: Frequency, Plus, "
                     "Minus, R, X, ImpedanceMagnitude, Phase", port=1, io="pamtktablewriter"),
    )

    def Finish(self, algorithm):
        table = self.Impedance
        columns = [table.GetColumnByName(n) for n in ("Frequency", "Plus", "Minus", "R", "X")]
        for row in range(table.GetNumberOfRows()):
            f, plus, minus, r, x = (c.GetValue(row) for c in columns)
            self.PrintLog("Z(%g Hz, %d-%d) = %.6g %+.6gj ohm" % (f, plus, minus, r, x))
