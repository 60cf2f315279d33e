"""pamtknetworkhemodynamics: vtkNetworkHemodynamics, 1D blood flow on a vascular graph or its 1D
mesh, cardiac cycles until periodic; the result at one time of the last cycle, and the probes'
time series. Or an svOneDSolver deck (-deckfile) run to its end; a graph can also be written as a
deck (-deckoutputfile)."""
import pamtk

from . import _script

_F = pamtk.vtkNetworkHemodynamics


class pamtkNetworkHemodynamics(_script.FilterScript):
    ScriptName = "pamtknetworkhemodynamics"
    ScriptDoc = ("1D blood flow on a vascular network (vtkNetworkHemodynamics): mass and momentum per "
                 "vessel, Newton-solved junctions, a flow inlet (constant or a table over one cycle), "
                 "resistance, Windkessel or reflection outlets, cycles until periodic; SI output")
    Filter = "vtkNetworkHemodynamics"
    Inputs = (
        _script.Data("Network", "i", "vtkPolyData", "the input graph or 1D mesh (one polyline per vessel, "
                     "oriented with the flow); not with -deckfile", io="vmtksurfacereader", required=False),
        _script.Data("InletTable", "inlet", "vtkTable", "optional inlet waveform over one cycle: columns "
                     "InletTimeArrayName [s] and InletFlowArrayName", port=1, io="pamtktablereader",
                     required=False),
    )
    Options = (
        _script.Option("DeckFileName", "deckfile", "str", "an svOneDSolver input deck (.in) to run instead "
                       "of the input graph (CGS; the deck defines the model and the run)", default=""),
        _script.Option("DeckUntilPeriodic", "deckperiodic", "bool", "run a pulsatile deck in whole cycles "
                       "until periodic instead of to its end time"),
        _script.Option("DeckOutputFileName", "deckoutputfile", "str", "also write the graph's network as an "
                       "svOneDSolver deck here", default=""),
        _script.Option("DeckTimeStep", "decktimestep", "float", "the written deck's svOneDSolver time step [s]",
                       range="(1e-9,1e3)"),
        _script.Option("LengthUnit", "lengthunit", "float", "metres per input unit (0.001: mm)", range="(1e-12,1e12)"),
        _script.Option("Density", "density", "float", "blood density [kg/m^3]", range="(1e-6,1e6)"),
        _script.Option("Viscosity", "viscosity", "float", "blood dynamic viscosity [Pa s]", range="(0.0,1e3)"),
        _script.Choice("WallLaw", "walllaw", "pressure-area law: expln (the paper's 9.11-9.12) or beta "
                       "(Boileau, openBF) or olufsen (svOneDSolver's)",
                       {"expln": _F.EXP_LN, "beta": _F.BETA, "olufsen": _F.OLUFSEN}),
        _script.Option("ReferencePressure", "referencepressure", "float", "the wall law's reference "
                       "(external) pressure [Pa]"),
        _script.Option("DefaultWaveSpeed", "wavespeed", "float", "pulse wave velocity [m/s] where the "
                       "input has no WaveSpeed cell array", range="(1e-6,1e6)"),
        _script.Choice("FrictionModel", "friction", "friction law: paper (9.8) or profile "
                       "(-2 (gamma + 2) pi nu u / S)", {"paper": _F.PAPER_FRICTION, "profile": _F.PROFILE_FRICTION}),
        _script.Option("VelocityProfileGamma", "gamma", "float", "velocity profile order of the profile "
                       "friction law (2: Poiseuille)", range="(0.0,1e3)"),
        _script.Option("MomentumFluxCoefficient", "alpha", "float", "momentum-flux coefficient alpha in "
                       "d(alpha Q^2/S)/dx (1: flat profile, 4/3: Poiseuille's)", range="(1.0,2.0)"),
        _script.Choice("InletQuantity", "inletquantity", "what the inlet table or -inletflow prescribes",
                       {"flow": _F.FLOW, "velocity": _F.VELOCITY, "pressure": _F.PRESSURE}),
        _script.Option("InletFlow", "inletflow", "float", "constant inlet value without an inlet table "
                       "(flow [m^3/s], velocity [m/s] or pressure [Pa])"),
        _script.Option("InletTimeArrayName", "inlettimearray", "str", "the inlet table's time column"),
        _script.Option("InletFlowArrayName", "inletflowarray", "str", "the inlet table's value column"),
        _script.Option("CardiacPeriod", "period", "float", "period of the inlet [s]", range="(1e-6,1e6)"),
        _script.Choice("OutletModel", "outletmodel", "outlet condition: resistance, windkessel (R1, C, R2) "
                       "or reflection", {"resistance": _F.RESISTANCE, "windkessel": _F.WINDKESSEL,
                                          "reflection": _F.REFLECTION}),
        _script.Option("OutletResistance", "resistance", "float", "outlet resistance [Pa s/m^3]", range="(0.0,)"),
        _script.Option("WindkesselR1", "r1", "float", "Windkessel proximal resistance [Pa s/m^3]", range="(0.0,)"),
        _script.Option("WindkesselC", "c", "float", "Windkessel compliance [m^3/Pa]", range="(0.0,)"),
        _script.Option("WindkesselR2", "r2", "float", "Windkessel distal resistance [Pa s/m^3]", range="(0.0,)"),
        _script.Option("OutletReflection", "reflection", "float", "outlets' reflection coefficient",
                       range="(-1.0,1.0)"),
        _script.Option("VenousPressure", "venouspressure", "float", "pressure downstream of the outlets [Pa]"),
        _script.Choice("JunctionPressure", "junctionpressure", "pressure matched across junctions: static "
                       "(the paper's 9.9) or total (p + rho u^2 / 2)",
                       {"static": _F.STATIC_PRESSURE, "total": _F.TOTAL_PRESSURE}),
        _script.Option("CellSize", "cellsize", "float", "computational node spacing along each vessel "
                       "(input units)", range="(1e-12,)"),
        _script.Choice("TimeScheme", "scheme", "time scheme: automatic (a deck implicit at its dt, a graph "
                       "explicit), explicit (the CFL step) or implicit (the box scheme: no stability limit, "
                       "mass conserved; no reflection outlets)",
                       {"automatic": _F.AUTOMATIC, "explicit": _F.EXPLICIT, "implicit": _F.IMPLICIT}),
        _script.Option("Courant", "courant", "float", "CFL number of the explicit time step", range="(0.05,1.0)"),
        _script.Option("ImplicitTimeStep", "implicittimestep", "float", "the implicit scheme's step [s] (0: "
                       "the deck's dt, a graph's 1 ms)", range="(0.0,1e3)"),
        _script.Option("ImplicitTheta", "theta", "float", "the implicit scheme's time weight (0.5: second "
                       "order, undamped)", range="(0.5,1.0)"),
        _script.Option("MaximumCycles", "maximumcycles", "int", "most cycles before giving up on "
                       "periodicity (an error)", range="(1,100000)"),
        _script.Option("ConvergenceTolerance", "tolerance", "float", "largest cycle-to-cycle pressure "
                       "change, relative to the pulse pressure", range="(0.0,1.0)"),
        _script.Option("NumberOfTimeSteps", "timesteps", "int", "output times in the last cycle", range="(2,100000)"),
    )
    Outputs = (
        _script.Data("Network", "o", "vtkPolyData", "the network at the first output time of the last "
                     "cycle: point data Pressure [Pa], Velocity [m/s], Area [m^2], Flow [m^3/s]; field data "
                     "per vessel peak and mean values", io="vmtksurfacewriter"),
        _script.Data("Probes", "probes", "vtkTable", "the last cycle at the vessels' mid-points: Time, "
                     "Pressure_<k>, Velocity_<k>, Flow_<k>; a deck's: every saved sample of each segment "
                     "end, <segment>_inlet_Pressure, _inlet_Flow, _outlet_Pressure, _outlet_Flow",
                     port=1, io="pamtktablewriter"),
    )

    def Configure(self, algorithm):
        if not self.DeckFileName and self.Network is None:
            self.PrintError("Error: %s: no input Network and no -deckfile (give -ifile FILE, pipe a graph "
                            "from an earlier script, or give an svOneDSolver deck)." % self.ScriptName)
        if self.DeckFileName and self.Network is not None:
            self.PrintError("Error: %s: both an input Network and -deckfile: the deck defines the whole "
                            "network (drop one)." % self.ScriptName)
        for member in ("DeckFileName", "DeckOutputFileName"):
            if not getattr(self, member):
                getattr(algorithm, "Set" + member)(None)

    def Finish(self, algorithm):
        fd = self.Network.GetFieldData()
        cycles, inflow, outflow = (fd.GetArray(n) for n in ("CyclesRun", "InflowVolume", "OutflowVolume"))
        if fd.GetArray("SegmentEndStatistics"):
            self.PrintLog("The deck %s: %d segments, %d time steps." % (
                self.DeckFileName, self.Network.GetNumberOfLines(), fd.GetArray("TimeSteps").GetValue(0)))
        elif cycles and inflow and outflow:
            self.PrintLog("Periodic after %d cycles; inflow %.6g m^3, outflow %.6g m^3 over the last."
                          % (cycles.GetValue(0), inflow.GetValue(0), outflow.GetValue(0)))
