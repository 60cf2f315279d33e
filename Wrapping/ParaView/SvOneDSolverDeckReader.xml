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
      <DoubleVectorProperty name="Courant" panel_visibility="advanced" command="SetCourant" number_of_elements="1" default_values="0.9">
        <DoubleRangeDomain name="range" min="0.05" max="1.0"/>
        <Documentation>The CFL number of pamtk's explicit time steps (the deck's dt is svOneDSolver's implicit one).</Documentation>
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
