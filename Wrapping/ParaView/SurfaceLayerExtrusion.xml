<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SurfaceLayerExtrusion" class="vtkSurfaceLayerExtrusion" label="Surface Layer Extrusion">
      <Documentation
        short_help="A skin layer of prisms on a tetrahedral mesh's outer boundary."
        long_help="Extrudes the outer boundary of a tetrahedral mesh by a layer of prisms, each split into 3 tetrahedra conformally (Dompierre et al. 1999), along robust normals, clamped where a prism would invert.">
        Input: a tetrahedral mesh with cell data Material. Output: the mesh and the layer's
        tetrahedra, cell data Material, LayerId, ElectrodeId; field data counts of non-manifold,
        clamped and collapsed vertices.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>A tetrahedral mesh with cell data Material.</Documentation>
      </InputProperty>
      <InputProperty name="ElectrodePolygons" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional electrode outlines: each polygon or polyline cell an electrode on the skin.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Thickness" command="SetThickness" number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Layer thickness in mesh units (mm).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="QualitySweeps" panel_visibility="advanced" command="SetQualitySweeps" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Sweeps of the layer quality improvement (0: off).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="QualityTarget" panel_visibility="advanced" command="SetQualityTarget" number_of_elements="1" default_values="5">
        <DoubleRangeDomain name="range" min="0" max="70"/>
        <Documentation>Layer tets scoring under this [deg] are improved, the score being min(dihedral quality, 50 / radius ratio): 5 means a smallest dihedral angle under 5 deg or a radius ratio over 10.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ChooseSplits" panel_visibility="advanced" command="SetChooseSplits" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Choose each prism's split into 3 tets for quality (neighbouring prisms still agree on every diagonal); off: Dompierre's rule by vertex ids.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSubLayers" panel_visibility="advanced" command="SetNumberOfSubLayers" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>Prism layers the thickness is split into.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LayerMaterial" panel_visibility="advanced" command="SetLayerMaterial" number_of_elements="1" default_values="-1">
        <Documentation>Material of the layer (-1: one above the input's largest).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SkinTissueName" panel_visibility="advanced" command="SetSkinTissueName" number_of_elements="1" default_values="Skin (Dry)">
        <Documentation>The layer's name in TissueNames.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Electrodes" command="AddElectrode" clean_command="RemoveAllElectrodes"
                            repeat_command="1" number_of_elements_per_command="4" number_of_elements="0"
                            use_index="0">
        <Documentation>Electrodes: centre x, y, z and radius per electrode (a gel then a metal layer on the skin faces within the radius of the centre's nearest skin point).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ElectrodeGelThickness" command="SetElectrodeGelThickness" number_of_elements="1" default_values="1">
        <Documentation>Gel layer thickness of every electrode (mesh units).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ElectrodeMetalThickness" command="SetElectrodeMetalThickness" number_of_elements="1" default_values="0.5">
        <Documentation>Metal layer thickness of every electrode (mesh units).</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Skin layer">
        <Property name="Thickness"/>
        <Property name="NumberOfSubLayers"/>
        <Property name="LayerMaterial"/>
        <Property name="SkinTissueName"/>
      </PropertyGroup>
      <PropertyGroup label="Electrodes">
        <Property name="Electrodes"/>
        <Property name="ElectrodeGelThickness"/>
        <Property name="ElectrodeMetalThickness"/>
      </PropertyGroup>
      <PropertyGroup label="Quality">
        <Property name="QualitySweeps"/>
        <Property name="ChooseSplits"/>
        <Property name="QualityTarget"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="pamtk"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
