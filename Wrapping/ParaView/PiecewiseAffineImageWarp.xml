<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PiecewiseAffineImageWarp" class="vtkPiecewiseAffineImageWarp" label="Piecewise Affine Image Warp">
      <Documentation
        short_help="Warps a reference labeled image to a patient by piecewise affine maps on control planes."
        long_help="Per control plane (z = const): Delaunay triangulation of the patient points plus frame anchors, the same topology on the reference points, one affine map per triangle, folds untangled (Garanzha et al. 2021); between planes the linear combination of the two planes' maps by z.">
        Control points: a vtkPolyData (patient positions, point data ReferencePosition and
        optionally PlaneId) or a table with columns PlaneId, PatientX, PatientY, PatientZ,
        ReferenceX, ReferenceY, ReferenceZ (e.g. a CSV file). Outputs: the warped image (fold
        reports in field data), the displacement field, the triangulations.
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
        <Documentation>The reference image (labels or intensities).</Documentation>
      </InputProperty>
      <InputProperty name="ControlPoints" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <Documentation>The control points (see the filter's description).</Documentation>
      </InputProperty>
      <InputProperty name="OutputGeometry" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional: an image (e.g. the patient's) whose grid the output takes.</Documentation>
      </InputProperty>
      <StringVectorProperty name="ArrayName" command="SetArrayName" number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array to warp (the point arrays of the input).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Interpolation" command="SetInterpolation" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest (labels)"/>
          <Entry value="1" text="Linear (intensities)"/>
        </EnumerationDomain>
        <Documentation>Nearest neighbour for labels, trilinear for intensities.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="OutsideValue" panel_visibility="advanced" command="SetOutsideValue" number_of_elements="1" default_values="0">
        <Documentation>The value where the reference position leaves the input.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AuxiliaryGridSpacing" panel_visibility="advanced" command="SetAuxiliaryGridSpacing" number_of_elements="1" default_values="0">
        <Documentation>Spacing of the auxiliary points for untangling; 0: a twentieth of the image box.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RepairBlend" panel_visibility="advanced" command="SetRepairBlend" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Repair the blend between two planes where the linear combination of their maps folds: checked exactly on the common refinement of their triangulations, the folding triangles and rings of neighbours placed on every slice between the planes by the same barrier method against targets that cannot fold, slice after slice (smooth along z), so that every voxel's 3D Jacobian is positive. Off: the plain linear combination (the paper's), folds reported in FoldedVoxels.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ProduceDisplacementField" command="SetProduceDisplacementField" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Fill output 1 with the displacement field (reference - output position).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Warped" index="0"/>
      <OutputPort name="DisplacementField" index="1"/>
      <OutputPort name="Triangulations" index="2"/>
      <PropertyGroup label="Output">
        <Property name="OutputGeometry"/>
        <Property name="ArrayName"/>
        <Property name="Interpolation"/>
        <Property name="OutsideValue"/>
        <Property name="ProduceDisplacementField"/>
      </PropertyGroup>
      <PropertyGroup label="Blend">
        <Property name="AuxiliaryGridSpacing"/>
        <Property name="RepairBlend"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="pamtk"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
