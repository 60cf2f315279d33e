<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="LabelImageTetrahedralMesher" class="vtkLabelImageTetrahedralMesher"
                 label="Label Image Tetrahedral Mesher">
      <Documentation
        short_help="Multi-material tetrahedral mesh of a labeled image (CGAL Mesh_3)."
        long_help="Meshes every label > 0 of a labeled image with CGAL's Mesh_3: initialization on every connected component, Delaunay refinement to the facet and cell criteria (a cell size per label from an optional table), then the optimizers switched on.">
        Input: a vtkImageData of integer labels 0..255 (0: background). Optional second input:
        a table with columns Label, CellSize and optionally FacetSize, FacetDistance (every
        label of the image must have a row).
        Output: an unstructured grid of positively oriented tetrahedra with cell data Material.
        Sizes of 0 mean the defaults: facet size 4 h, facet distance 1 h, cell size 8 h (h the
        largest voxel spacing).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>The labeled image.</Documentation>
      </InputProperty>
      <InputProperty name="SizeTable" port_index="1" command="SetInputConnection">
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
        <Documentation>Optional cell size per label: columns Label and CellSize.</Documentation>
      </InputProperty>
      <StringVectorProperty name="LabelArrayName" command="SetLabelArrayName" number_of_elements="1"
                            default_values="">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array of labels (the point arrays of the input).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="FacetAngle" panel_visibility="advanced" command="SetFacetAngle" number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="1" max="30"/>
        <Documentation>Lower bound of the surface facets' angles [deg].</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FacetSize" command="SetFacetSize" number_of_elements="1" default_values="0">
        <Documentation>Upper bound of the surface facets' radii (0: 4 voxels).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FacetDistance" command="SetFacetDistance" number_of_elements="1" default_values="0">
        <Documentation>Largest distance of the surface from the label interfaces (0: 1 voxel).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CellRadiusEdgeRatio" panel_visibility="advanced" command="SetCellRadiusEdgeRatio" number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="2" max="100"/>
        <Documentation>Upper bound of a tetrahedron's circumradius over its shortest edge.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefaultCellSize" command="SetDefaultCellSize" number_of_elements="1" default_values="0">
        <Documentation>Upper bound of the tetrahedra's circumradii for labels without a row in the size table (0: 8 voxels).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seeding" panel_visibility="advanced" command="SetSeeding" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="From the domain (random rays)"/>
          <Entry value="1" text="Face-connected components"/>
          <Entry value="2" text="Components (faces, edges, corners)"/>
        </EnumerationDomain>
        <Documentation>The refinement's initial points: random rays from the domain's centre (small parts may be missed), points on every face-connected component of every label (CGAL's image initialization), or on every component connected through faces, edges or corners (one seed per one-voxel layer instead of one per diagonal fragment).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MinimumComponentSize" panel_visibility="advanced" command="SetMinimumComponentSize" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Components (faces, edges, corners) of fewer voxels take the label they share most faces with before meshing; 0: off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Odt" panel_visibility="advanced" command="SetOdt" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Optimal Delaunay triangulation smoothing.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Lloyd" panel_visibility="advanced" command="SetLloyd" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Lloyd smoothing.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Perturb" panel_visibility="advanced" command="SetPerturb" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Sliver perturbation.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Exude" panel_visibility="advanced" command="SetExude" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Sliver exudation (sequential meshing only: not run with Parallel).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="OptimizerTimeLimit" panel_visibility="advanced" command="SetOptimizerTimeLimit" number_of_elements="1" default_values="0">
        <Documentation>Seconds per optimizer; 0 (default): no limit, so the same seed gives the same mesh on any machine. A limit makes the mesh depend on the machine's speed.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SliverBound" panel_visibility="advanced" command="SetSliverBound" number_of_elements="1" default_values="12">
        <Documentation>The minimum dihedral angle [deg] perturb and exude aim at.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Improve" command="SetImprove" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>pamtk's sliver removal after Mesh_3: edge removals, 2-3 flips, smoothing of vertices inside one material, edge splits, vertex slides along surfaces and feature curves (volumes kept exactly), surface edge flips and splits of surface edges under fold caps, on the tets whose min(smallest dihedral, 180 - largest) is under ImprovementAngle, then around those left. The reference body at the paper's density (parallel, six runs): smallest dihedral to 9.8-12.3 deg (at least 10 in five), largest to 165.0-166.2 deg (at most 165 in three), tets under 15 deg 4.0% to 0.001%, for +37-46% of Mesh_3's time.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ImprovementAngle" panel_visibility="advanced" command="SetImprovementAngle" number_of_elements="1" default_values="15">
        <DoubleRangeDomain name="range" min="1" max="60"/>
        <Documentation>[deg] the tets worked on: min(smallest dihedral angle, 180 - largest) under this.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Improve" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumSurfaceBend" panel_visibility="advanced" command="SetMaximumSurfaceBend" number_of_elements="1" default_values="20">
        <DoubleRangeDomain name="range" min="0" max="90"/>
        <Documentation>[deg] where the surface bends by at most this, vertices on one surface or feature curve slide along it (every material keeps its volume) and surface edges are flipped (a flat tet on an interface goes to the other side, moving the surface by its thickness); 0 keeps every interface exactly.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Improve" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LabelWeightSigma" panel_visibility="advanced" command="SetLabelWeightSigma" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Label weights for smooth surfaces: the Gaussian's standard deviation in image units (about one voxel); 0: off.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ProtectBoxEdges" panel_visibility="advanced" command="SetProtectBoxEdges" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Protect the lines where labels meet the image box (for labels cut by the box).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureEdgeSize" panel_visibility="advanced" command="SetFeatureEdgeSize" number_of_elements="1" default_values="0">
        <Documentation>Sampling of the protected lines; 0: FacetSize.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ProtectBoxEdges" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RefinementSpheres" command="AddRefinementSphere" clean_command="RemoveAllRefinementSpheres"
                            repeat_command="1" number_of_elements_per_command="5" number_of_elements="0"
                            use_index="0">
        <Documentation>Local refinement: centre x, y, z, radius and the facet size cap within it, per sphere (e.g. at electrode sites).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" panel_visibility="advanced" command="SetSeed" number_of_elements="1" default_values="0">
        <Documentation>Seed of CGAL's random generator (the same seed, the same mesh).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Parallel" command="SetParallel" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>CGAL's parallel (TBB) meshing: faster, not reproducible, without Mesh_3's exuder (CGAL 5.5's parallel exuder can fail to end; Improve takes the slivers instead).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Sizes">
        <Property name="FacetSize"/>
        <Property name="FacetDistance"/>
        <Property name="DefaultCellSize"/>
        <Property name="RefinementSpheres"/>
        <Property name="FacetAngle"/>
        <Property name="CellRadiusEdgeRatio"/>
      </PropertyGroup>
      <PropertyGroup label="Image">
        <Property name="LabelArrayName"/>
        <Property name="Seeding"/>
        <Property name="MinimumComponentSize"/>
        <Property name="LabelWeightSigma"/>
        <Property name="ProtectBoxEdges"/>
        <Property name="FeatureEdgeSize"/>
      </PropertyGroup>
      <PropertyGroup label="Optimization">
        <Property name="Odt"/>
        <Property name="Lloyd"/>
        <Property name="Perturb"/>
        <Property name="Exude"/>
        <Property name="OptimizerTimeLimit"/>
        <Property name="SliverBound"/>
        <Property name="Improve"/>
        <Property name="ImprovementAngle"/>
        <Property name="MaximumSurfaceBend"/>
        <Property name="Seed"/>
        <Property name="Parallel"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="pamtk"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
