<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="VesselSegmentation" class="vtkVesselSegmentation" label="Vessel Segmentation">
      <Documentation
        short_help="Vessel surface from a CT or MR volume and seeds (ITK threshold level set)."
        long_help="Intensity window from the seeds, the connected region between the seeds, ITK's threshold level set, marching cubes at the zero level, volume-keeping smoothing.">
        Seeds: points inside the vessels (the first is the source; the vessel between it and
        the others is kept). Output 0: the surface; output 1: the level-set image.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>The CT or MR volume (scalars).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Seeds" command="AddSeed" clean_command="RemoveAllSeeds"
                            repeat_command="1" number_of_elements_per_command="3" number_of_elements="0" use_index="0">
        <Documentation>Seed points inside the vessels (x, y, z each).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Lower" command="SetLower" number_of_elements="1" default_values="0">
        <Documentation>The lumen's lowest intensity (Lower >= Upper: the window from the seeds).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Upper" command="SetUpper" number_of_elements="1" default_values="0">
        <Documentation>The lumen's highest intensity.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WindowSigmas" panel_visibility="advanced" command="SetWindowSigmas" number_of_elements="1" default_values="8">
        <Documentation>The automatic window: the seeds' mean -/+ this many standard deviations.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ClipBetweenSeeds" command="SetClipBetweenSeeds" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Keep only the vessel between the first seed and the others.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EndMargin" panel_visibility="advanced" command="SetEndMargin" number_of_elements="1" default_values="10">
        <Documentation>The geodesic detour allowed between seeds (branches end about half of it beyond the seeds).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PropagationScaling" panel_visibility="advanced" command="SetPropagationScaling" number_of_elements="1" default_values="1">
        <Documentation>Level set: propagation weight.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CurvatureScaling" panel_visibility="advanced" command="SetCurvatureScaling" number_of_elements="1" default_values="1">
        <Documentation>Level set: curvature (smoothing) weight.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumIterations" panel_visibility="advanced" command="SetMaximumIterations" number_of_elements="1" default_values="300">
        <Documentation>Level set: iteration limit.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothingIterations" command="SetSmoothingIterations" number_of_elements="1" default_values="20">
        <Documentation>Windowed-sinc smoothing passes of the surface.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Surface" index="0"/>
      <OutputPort name="LevelSet" index="1"/>
      <PropertyGroup label="Seeds and window">
        <Property name="Seeds"/>
        <Property name="Lower"/>
        <Property name="Upper"/>
        <Property name="WindowSigmas"/>
        <Property name="ClipBetweenSeeds"/>
        <Property name="EndMargin"/>
      </PropertyGroup>
      <PropertyGroup label="Level set">
        <Property name="PropagationScaling"/>
        <Property name="CurvatureScaling"/>
        <Property name="MaximumIterations"/>
        <Property name="SmoothingIterations"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="pamtk"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
