<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="BioimpedanceSolver" class="vtkBioimpedanceSolver" label="Bioimpedance Solver">
      <Documentation
        short_help="Complex P1 FEM of div(C grad U) = 0: potential, current density and measured impedance."
        long_help="Solves the bioimpedance problem (the paper's eqs 9.1-9.5) on a tetrahedral mesh with cell data Material and ElectrodeId: current I0 in and out by two electrodes, the impedance Z = (U+ - U-)/I0 of measuring pairs at each frequency.">
        Tissue properties by name (field data TissueNames) from Gabriel et al. 1996, or the
        optional material table (columns Material, Conductivity [S/m], RelativePermittivity).
        GMRES on the real block form with the PRESB preconditioner (COCG where it does not
        apply, or always COCG: SolverMethod), both on an algebraic multigrid (hypre BoomerAMG)
        kept across the frequencies of a sweep. Output 0: the mesh with Potential, CurrentDensity and field data
        Impedance; output 1: the impedance table (Frequency, Plus, Minus, R, X, |Z|, Phase).
      </Documentation>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Impedance" index="1"/>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>Tetrahedra with cell data Material and ElectrodeId (e.g. from SurfaceLayerExtrusion).</Documentation>
      </InputProperty>
      <InputProperty name="MaterialProperties" port_index="1" command="SetInputConnection">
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
        <Documentation>Optional user values: columns Material, Conductivity [S/m], RelativePermittivity (e.g. a CSV file).</Documentation>
      </InputProperty>
      <InputProperty name="ElectrodeFaces" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional face selection: boundary triangles of the mesh with cell data ElectrodeId (replaces the cells' ElectrodeId).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Frequencies" command="AddFrequency" clean_command="RemoveAllFrequencies"
                            repeat_command="1" number_of_elements_per_command="1" number_of_elements="1"
                            default_values="50000" use_index="0">
        <Documentation>The frequencies [Hz] solved (a list is a sweep).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SourceElectrode" command="SetSourceElectrode" number_of_elements="1" default_values="0">
        <Documentation>The electrode the current enters by.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SinkElectrode" command="SetSinkElectrode" number_of_elements="1" default_values="1">
        <Documentation>The electrode the current leaves by.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Current" command="SetCurrent" number_of_elements="1" default_values="0.001">
        <Documentation>I0 [A].</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MeasuringPairs" command="AddMeasuringPair" clean_command="RemoveAllMeasuringPairs"
                         repeat_command="1" number_of_elements_per_command="2" number_of_elements="0"
                         use_index="0">
        <Documentation>Voltage pairs (plus, minus); none: the current pair.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ContactImpedance" command="SetContactImpedance" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Contact impedance of every electrode [ohm m^2] for the complete electrode model (0: off, the paper's imposed current density).</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="GroundPointId" panel_visibility="advanced" command="SetGroundPointId" number_of_elements="1" default_values="-1">
        <Documentation>The point held at U = 0 (-1: the vertex farthest from the electrodes).</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="LengthUnit" panel_visibility="advanced" command="SetLengthUnit" number_of_elements="1" default_values="0.001">
        <Documentation>Metres per mesh unit (0.001: millimetres).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SolverMethod" panel_visibility="advanced" command="SetSolverMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="GMRES with PRESB (COCG where it does not apply)"/>
          <Entry value="1" text="COCG"/>
        </EnumerationDomain>
        <Documentation>The Krylov method: GMRES on the real block form with the PRESB preconditioner when the multigrid was built for the frequency and every Im C is >= 0, COCG otherwise; or always COCG.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" panel_visibility="advanced" command="SetTolerance" number_of_elements="1" default_values="1e-10">
        <Documentation>Relative residual at which the Krylov iteration stops.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxIterations" panel_visibility="advanced" command="SetMaxIterations" number_of_elements="1" default_values="500">
        <Documentation>Krylov iteration limit (more is an error).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FieldFrequencyIndex" panel_visibility="advanced" command="SetFieldFrequencyIndex" number_of_elements="1" default_values="0">
        <Documentation>Which frequency's potential and current density go to the mesh.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FrequencyGroups" panel_visibility="advanced" command="SetFrequencyGroups" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Under MPI: the ranks split into this many groups, each solving its contiguous block of the frequencies, distributed over its ranks. 1 (default): every frequency solved by all the ranks together. Must divide the number of ranks and be at most the number of frequencies.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Distributed" panel_visibility="advanced" command="SetDistributed" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Under MPI (pvbatch on several ranks), whether the ranks solve together on the whole mesh gathered from their pieces (on), or each rank its own input alone (off).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PartitionMethod" panel_visibility="advanced" command="SetPartitionMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Coordinate bisection"/>
          <Entry value="1" text="METIS"/>
        </EnumerationDomain>
        <Documentation>How the mesh's points are split among the ranks of a distributed solve.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Measurement">
        <Property name="Frequencies"/>
        <Property name="SourceElectrode"/>
        <Property name="SinkElectrode"/>
        <Property name="Current"/>
        <Property name="MeasuringPairs"/>
        <Property name="ContactImpedance"/>
      </PropertyGroup>
      <PropertyGroup label="Solver">
        <Property name="GroundPointId"/>
        <Property name="LengthUnit"/>
        <Property name="SolverMethod"/>
        <Property name="Tolerance"/>
        <Property name="MaxIterations"/>
        <Property name="FieldFrequencyIndex"/>
        <Property name="FrequencyGroups"/>
        <Property name="Distributed"/>
        <Property name="PartitionMethod"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="pamtk"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
