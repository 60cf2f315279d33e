<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TetrahedralMeshQuality" class="vtkTetrahedralMeshQuality" label="Tetrahedral Mesh Quality">
      <Documentation
        short_help="Quality report of a multi-material tetrahedral mesh."
        long_help="Per tet: smallest and largest dihedral angle, radius ratio, signed volume; per material a summary table; a histogram of the smallest dihedral angle.">
        Output 0: the mesh with cell data MinDihedralAngle, MaxDihedralAngle, RadiusRatio,
        Volume. Output 1: one row per material (tets, inverted, angle range, radius ratio,
        volume). Output 2: histogram of the smallest dihedral angle per material.
      </Documentation>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Summary" index="1"/>
      <OutputPort name="Histogram" index="2"/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>A tetrahedral mesh (cell data Material optional).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="HistogramBinWidth" command="SetHistogramBinWidth" number_of_elements="1" default_values="5">
        <DoubleRangeDomain name="range" min="0.1" max="90"/>
        <Documentation>Histogram bin width [deg].</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="pamtk"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
