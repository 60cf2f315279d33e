<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="VoronoiCenterlines" class="vtkVoronoiCenterlines" label="Voronoi Centerlines">
      <Documentation
        short_help="Centerlines of a vessel surface from its Voronoi diagram (as VMTK, without VMTK)."
        long_help="Antiga's method: the internal Voronoi diagram of the surface points (CGAL's 3D Delaunay), maximum inscribed sphere radii, minimal paths with cost 1/R from the source seed to each target seed.">
        Seeds: the open profiles' centres (the largest is the source by default, all others the
        targets) or surface point ids. Output 0: one polyline per target with point data
        MaximumInscribedSphereRadius (the input of Centerline Graph Builder); output 1: the
        internal Voronoi diagram.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The vessel surface (closed, or with open-ended profiles).</Documentation>
      </InputProperty>
      <IntVectorProperty name="SeedSelection" command="SetSeedSelection" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Point ids"/>
          <Entry value="1" text="Open profiles"/>
          <Entry value="2" text="Seed points"/>
        </EnumerationDomain>
        <Documentation>Seeds from the open profiles' centres, or from surface point ids.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="SourceSeedId" command="SetSourceSeedId" number_of_elements="1" default_values="-1">
        <Documentation>Point ids: the source point.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="TargetSeedIds" command="AddTargetSeedId" clean_command="RemoveAllTargetSeedIds"
                            repeat_command="1" number_of_elements_per_command="1" number_of_elements="0" use_index="0">
        <Documentation>Point ids: the target points.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="SourceSeedPoint" command="SetSourceSeedPoint" number_of_elements="3" default_values="0 0 0">
        <Documentation>Seed points: the source position (the nearest surface point).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetSeedPoints" command="AddTargetSeedPoint" clean_command="RemoveAllTargetSeedPoints"
                            repeat_command="1" number_of_elements_per_command="3" number_of_elements="0" use_index="0">
        <Documentation>Seed points: the target positions.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SourceProfile" command="SetSourceProfile" number_of_elements="1" default_values="-1">
        <Documentation>Open profiles: the source profile (-1: the largest).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TargetProfiles" command="AddTargetProfile" clean_command="RemoveAllTargetProfiles"
                         repeat_command="1" number_of_elements_per_command="1" number_of_elements="0" use_index="0">
        <Documentation>Open profiles: the targets (none: all others).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothingIterations" panel_visibility="advanced" command="SetSmoothingIterations" number_of_elements="1" default_values="10">
        <Documentation>Laplacian smoothing passes of each line.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ResamplingStepLength" panel_visibility="advanced" command="SetResamplingStepLength" number_of_elements="1" default_values="0">
        <Documentation>Uniform resampling step (input units); 0: none.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="RadiusArrayName" panel_visibility="advanced" command="SetRadiusArrayName" number_of_elements="1"
                            default_values="MaximumInscribedSphereRadius">
        <Documentation>The radius array's name.</Documentation>
      </StringVectorProperty>
      <OutputPort name="Centerlines" index="0"/>
      <OutputPort name="VoronoiDiagram" index="1"/>
      <PropertyGroup label="Seeds">
        <Property name="SeedSelection"/>
        <Property name="SourceSeedId"/>
        <Property name="TargetSeedIds"/>
        <Property name="SourceSeedPoint"/>
        <Property name="TargetSeedPoints"/>
        <Property name="SourceProfile"/>
        <Property name="TargetProfiles"/>
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="SmoothingIterations"/>
        <Property name="ResamplingStepLength"/>
        <Property name="RadiusArrayName"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="pamtk"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
