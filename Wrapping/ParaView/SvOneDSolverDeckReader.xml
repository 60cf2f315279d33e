<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SvOneDSolverDeckReader" class="vtkNetworkHemodynamics" label="svOneDSolver Deck">
      <Documentation
        short_help="Runs an svOneDSolver (SimVascular 1D) input deck with pamtk's network solver."
        long_help="Reads a SimVascular svOneDSolver input deck (.in: MODEL, NODE, JOINT, SEGMENT, DATATABLE, MATERIAL, SOLVEROPTIONS; CGS units) and runs it with vtkNetworkHemodynamics to the deck's end time.">
        Output 0: the segments as polylines through their NODE positions [m] with Pressure [Pa],
        Velocity [m/s], Area [m^2] and Flow [m^3/s] at the last cycle's saved times (a temporal
        output; a steady deck: its final state), field data SegmentName and SegmentEndStatistics
        (per segment inlet and outlet pressure and flow mean, min, max over the last cycle).
        Output 1: every saved sample of each segment end's pressure and flow. What pamtk's model
        lacks (CORONARY outlets, BRANCH minor losses, time-varying outlet values) is an error
        naming the card and its line.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetDeckFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The svOneDSolver input deck (.in).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="UntilPeriodic" command="SetDeckUntilPeriodic" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Run a pulsatile deck in whole cycles until periodic (the time steps are then the last cycle's phases) instead of to the deck's end time.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TimeScheme" command="SetTimeScheme" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Explicit"/>
          <Entry value="2" text="Implicit"/>
        </EnumerationDomain>
        <Documentation>The time scheme. Automatic: a deck implicit at its own dt, a graph explicit. Explicit: the hybrid Lax-Wendroff / Rusanov scheme at Courant x the CFL step of the shortest cell. Implicit: the box scheme (no stability limit, mass conserved exactly) at ImplicitTimeStep; it has no reflection outlets.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ImplicitTimeStep" panel_visibility="advanced" command="SetImplicitTimeStep" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>The implicit scheme's step [s]; 0: the deck's dt (a graph: 1 ms).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ImplicitTheta" panel_visibility="advanced" command="SetImplicitTheta" number_of_elements="1" default_values="0.55">
        <DoubleRangeDomain name="range" min="0.5" max="1"/>
        <Documentation>The implicit scheme's time weight: 0.5 second order and undamped, above it the shortest waves are damped (0.55 default).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Courant" panel_visibility="advanced" command="SetCourant" number_of_elements="1" default_values="0.9">
        <DoubleRangeDomain name="range" min="0.05" max="1.0"/>
        <Documentation>The CFL number of the explicit scheme's time steps (TimeScheme Explicit).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <OutputPort name="Segments" index="0"/>
      <OutputPort name="Samples" index="1"/>
      <Hints>
        <ReaderFactory extensions="in" file_description="svOneDSolver input deck"/>
        <ShowInMenu category="pamtk"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
