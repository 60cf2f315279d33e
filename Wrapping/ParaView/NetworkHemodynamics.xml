<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="NetworkHemodynamics" class="vtkNetworkHemodynamics" label="Network Hemodynamics">
      <Documentation
        short_help="1D blood flow on a vascular graph or 1D mesh."
        long_help="Solves the paper's 1D model (mass, momentum with friction, exp/ln or beta wall law) on every vessel, with Newton-solved junctions, a flow inlet and resistance or Windkessel outlets, over cardiac cycles until periodic.">
        Input: a vascular graph or 1D mesh (one polyline per vessel, cell data MeanRadius or
        ReferenceRadius; optional WaveSpeed, StenosisDiameterFactor, StenosisResistanceFactor,
        StartResistance, EndResistance). Optional second input: a table of the inlet flow (Time,
        Flow). Output: the geometry with Pressure, Velocity, Area and Flow at the times of the
        last cycle (a temporal output), per-vessel peak and mean values in field data, and a
        table of the last cycle at each vessel's mid-point. All outputs in SI units.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The vascular graph or its 1D mesh.</Documentation>
      </InputProperty>
      <InputProperty name="InletTable" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional inlet flow over one cycle: columns Time [s] and Flow [m^3/s]. Times increase from t &gt;= 0 and span at most CardiacPeriod; negative times or a longer table are errors.</Documentation>
      </InputProperty>
      <StringVectorProperty name="DeckOutputFileName" panel_visibility="advanced" command="SetDeckOutputFileName" number_of_elements="1" default_values="" animateable="0">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="in" file_description="svOneDSolver input deck"/>
          <AcceptAnyFile/>
        </Hints>
        <Documentation>Also write the graph's network as an svOneDSolver deck (.in) here (empty: none). With the Olufsen wall and the profile friction the deck is the same model; other walls are written with the same wave speed, with a warning.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="DeckTimeStep" panel_visibility="advanced" command="SetDeckTimeStep" number_of_elements="1" default_values="0.001">
        <Documentation>The written deck's svOneDSolver time step [s].</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LengthUnit" panel_visibility="advanced" command="SetLengthUnit" number_of_elements="1" default_values="0.001">
        <Documentation>Metres per input unit (0.001: input in mm).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Density" panel_visibility="advanced" command="SetDensity" number_of_elements="1" default_values="1050">
        <Documentation>Blood density [kg/m^3].</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Viscosity" panel_visibility="advanced" command="SetViscosity" number_of_elements="1" default_values="0.004">
        <Documentation>Blood dynamic viscosity [Pa s].</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="WallLaw" command="SetWallLaw" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="exp/ln (paper)"/>
          <Entry value="1" text="beta (Boileau, openBF)"/>
          <Entry value="2" text="Olufsen (svOneDSolver)"/>
        </EnumerationDomain>
        <Documentation>Pressure-area law of the vessel wall.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DefaultWaveSpeed" command="SetDefaultWaveSpeed" number_of_elements="1" default_values="8">
        <Documentation>Pulse wave velocity c_k [m/s] where the input has no WaveSpeed cell array.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FrictionModel" command="SetFrictionModel" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="paper (9.8)"/>
          <Entry value="1" text="velocity profile (gamma)"/>
        </EnumerationDomain>
        <Documentation>Friction law.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VelocityProfileGamma" panel_visibility="advanced" command="SetVelocityProfileGamma" number_of_elements="1" default_values="2">
        <Documentation>Velocity profile order gamma (2: Poiseuille) of the profile friction law.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FrictionModel" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MomentumFluxCoefficient" panel_visibility="advanced" command="SetMomentumFluxCoefficient" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1" max="2"/>
        <Documentation>The momentum-flux coefficient alpha in d(alpha Q^2/S)/dx: 1 (a flat profile, the paper's and openBF's), 4/3 for Poiseuille's profile.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="InletFlow" command="SetInletFlow" number_of_elements="1" default_values="5e-6">
        <Documentation>Constant inlet flow [m^3/s] when no inlet table is given.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="JunctionPressure" panel_visibility="advanced" command="SetJunctionPressure" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="static (the paper's 9.9)"/>
          <Entry value="1" text="total (p + rho u^2 / 2)"/>
        </EnumerationDomain>
        <Documentation>The pressure matched across junctions.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutletModel" command="SetOutletModel" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="resistance"/>
          <Entry value="1" text="Windkessel (R1, C, R2)"/>
          <Entry value="2" text="reflection coefficient"/>
        </EnumerationDomain>
        <Documentation>Outlet boundary condition.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="OutletResistance" command="SetOutletResistance" number_of_elements="1" default_values="1e9">
        <Documentation>Outlet resistance [Pa s/m^3].</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="OutletModel" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WindkesselR1" command="SetWindkesselR1" number_of_elements="1" default_values="1e8">
        <Documentation>Windkessel proximal resistance [Pa s/m^3].</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="OutletModel" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WindkesselR2" command="SetWindkesselR2" number_of_elements="1" default_values="1e9">
        <Documentation>Windkessel distal resistance [Pa s/m^3].</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="OutletModel" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WindkesselC" command="SetWindkesselC" number_of_elements="1" default_values="1e-10">
        <Documentation>Windkessel compliance [m^3/Pa].</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="OutletModel" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OutletReflection" command="SetOutletReflection" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="-1" max="1"/>
        <Documentation>Reflection coefficient of the outlets (0: non-reflecting).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="OutletModel" value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="InletQuantity" command="SetInletQuantity" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="flow [m^3/s]"/>
          <Entry value="1" text="velocity [m/s]"/>
          <Entry value="2" text="pressure [Pa]"/>
        </EnumerationDomain>
        <Documentation>What the inlet table (or InletFlow) prescribes.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VenousPressure" command="SetVenousPressure" number_of_elements="1" default_values="0">
        <Documentation>Pressure downstream of the outlets [Pa].</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TimeScheme" command="SetTimeScheme" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Explicit"/>
          <Entry value="2" text="Implicit"/>
        </EnumerationDomain>
        <Documentation>The time scheme. Automatic: a graph explicit. Explicit: the hybrid Lax-Wendroff / Rusanov scheme at Courant x the CFL step of the shortest cell. Implicit: the box scheme (no stability limit, mass conserved exactly) at ImplicitTimeStep; it has no reflection outlets.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Courant" panel_visibility="advanced" command="SetCourant" number_of_elements="1" default_values="0.9">
        <DoubleRangeDomain name="range" min="0.05" max="1.0"/>
        <Documentation>The CFL number of the explicit scheme's time steps.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ImplicitTimeStep" panel_visibility="advanced" command="SetImplicitTimeStep" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>The implicit scheme's step [s]; 0: 1 ms.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ImplicitTheta" panel_visibility="advanced" command="SetImplicitTheta" number_of_elements="1" default_values="0.55">
        <DoubleRangeDomain name="range" min="0.5" max="1"/>
        <Documentation>The implicit scheme's time weight: 0.5 second order and undamped, above it the shortest waves are damped (0.55 default).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CellSize" panel_visibility="advanced" command="SetCellSize" number_of_elements="1" default_values="1">
        <Documentation>Computational node spacing along each vessel [input units].</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CardiacPeriod" command="SetCardiacPeriod" number_of_elements="1" default_values="1">
        <Documentation>Period of the inlet flow [s]; an inlet table spans at most one period.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumCycles" panel_visibility="advanced" command="SetMaximumCycles" number_of_elements="1" default_values="30">
        <Documentation>Most cardiac cycles to run before giving up on periodicity.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConvergenceTolerance" panel_visibility="advanced" command="SetConvergenceTolerance" number_of_elements="1" default_values="0.001">
        <Documentation>Largest cycle-to-cycle pressure change, relative to the pulse pressure.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfTimeSteps" command="SetNumberOfTimeSteps" number_of_elements="1" default_values="50">
        <Documentation>Output times in the last cycle.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <OutputPort name="Flow" index="0"/>
      <OutputPort name="Probes" index="1"/>
      <Hints>
        <ShowInMenu category="pamtk"/>
      </Hints>
      <PropertyGroup label="Blood and wall">
        <Property name="LengthUnit"/>
        <Property name="Density"/>
        <Property name="Viscosity"/>
        <Property name="WallLaw"/>
        <Property name="DefaultWaveSpeed"/>
        <Property name="FrictionModel"/>
        <Property name="VelocityProfileGamma"/>
      </PropertyGroup>
      <PropertyGroup label="Inlet">
        <Property name="InletQuantity"/>
        <Property name="InletFlow"/>
        <Property name="CardiacPeriod"/>
      </PropertyGroup>
      <PropertyGroup label="Outlets and junctions">
        <Property name="OutletModel"/>
        <Property name="OutletResistance"/>
        <Property name="WindkesselR1"/>
        <Property name="WindkesselR2"/>
        <Property name="WindkesselC"/>
        <Property name="OutletReflection"/>
        <Property name="VenousPressure"/>
        <Property name="JunctionPressure"/>
      </PropertyGroup>
      <PropertyGroup label="Time stepping">
        <Property name="TimeScheme"/>
        <Property name="Courant"/>
        <Property name="ImplicitTimeStep"/>
        <Property name="ImplicitTheta"/>
        <Property name="CellSize"/>
        <Property name="MaximumCycles"/>
        <Property name="ConvergenceTolerance"/>
        <Property name="NumberOfTimeSteps"/>
      </PropertyGroup>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
