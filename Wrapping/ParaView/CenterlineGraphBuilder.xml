<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="CenterlineGraphBuilder" class="vtkCenterlineGraphBuilder"
                 label="Centerline Graph Builder">
      <Documentation
        short_help="Vascular graph from VMTK centerlines."
        long_help="Skeletonises centerlines (one polyline per inlet-outlet path, with a radius point array) into a vascular graph: coinciding parts merged, split at branching points, short branches merged (Sect. 9.4.1 of the paper).">
        Input: VMTK centerlines (vtkPolyData polylines) with the point array of maximum
        inscribed sphere radii. A point of one centerline within the interpolated radius of a
        segment of another is inside it; where a centerline leaves another is a branching
        point. Edges shorter than MinimumBranchLengthFactor x radius between two junctions
        become one node; short stubs are removed (see PreserveOpenings). Output 0 (Graph): one
        polyline per edge, node ids shared, cell data EdgeId, StartNodeId, EndNodeId, Length,
        MeanRadius. Output 1 (Nodes): NodeId, Degree, NodeType (0 inlet, 1 outlet,
        2 junction). Output 2 (Tracts): the centerlines split per edge with VMTK's
        CenterlineIds, TractIds, GroupIds, Blanking.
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
        <Documentation>Centerlines: polylines with a point array of radii.</Documentation>
      </InputProperty>
      <StringVectorProperty name="RadiusArrayName" command="SetRadiusArrayName"
                            number_of_elements="1" default_values="MaximumInscribedSphereRadius">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Point array of radii (VMTK: MaximumInscribedSphereRadius).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="RootCenterlineId" panel_visibility="advanced" command="SetRootCenterlineId"
                         number_of_elements="1" default_values="-1">
        <Documentation>Root centerline (index among the input lines); -1 takes the line whose first point has the largest radius.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumBranchLengthFactor" command="SetMinimumBranchLengthFactor"
                            number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>Delta = factor x local radius: the minimal branch length (paper: 2 to 4).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PreserveOpenings" command="SetPreserveOpenings"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Keep short stubs that end at a distinct inlet or outlet; off removes every stub shorter than Delta.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BlankJunctions" panel_visibility="advanced" command="SetBlankJunctions"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Tracts output: blank the points within each junction's sphere, as vmtkbranchextractor does.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Graph" index="0"/>
      <OutputPort name="Nodes" index="1"/>
      <OutputPort name="Tracts" index="2"/>
      <Hints>
        <ShowInMenu category="pamtk"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
