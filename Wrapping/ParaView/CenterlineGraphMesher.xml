<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="CenterlineGraphMesher" class="vtkCenterlineGraphMesher"
                 label="Centerline Graph Mesher">
      <Documentation
        short_help="Uniform 1D mesh nodes on every edge of a vascular graph."
        long_help="Resamples each edge of a vascular graph (the Graph output of Centerline Graph Builder) with equally spaced nodes, spacing at most MaximumSpacing, graph nodes kept and shared.">
        Each edge gets n + 1 equally spaced nodes, n the smallest number with L / n at most
        MaximumSpacing and at least MinimumNodesPerEdge nodes. Radius is interpolated linearly
        in arc length; point data Abscissa is the distance from the nearest inlet; cell data
        keeps the graph's arrays and adds NodeSpacing and NumberOfSegments.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>The vascular graph: one polyline per edge with shared node points.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MaximumSpacing" command="SetMaximumSpacing"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-6"/>
        <Documentation>Largest node spacing along an edge, in input units (mm).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MinimumNodesPerEdge" command="SetMinimumNodesPerEdge"
                         number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="2"/>
        <Documentation>Fewest nodes per edge, its two graph nodes included.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="RadiusArrayName" command="SetRadiusArrayName"
                            number_of_elements="1" default_values="MaximumInscribedSphereRadius">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Point array of radii of the graph.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="pamtk"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
