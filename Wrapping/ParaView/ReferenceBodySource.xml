<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="ReferenceBodySource" class="vtkReferenceBodySource" label="Reference Body Source">
      <Documentation
        short_help="pamtk's labeled reference body of a standing adult."
        long_help="A labeled image (mm, LPS axes) of a standing adult built from anthropometric proportions: fat, muscle, bones with marrow, brain, lungs, heart with blood, abdominal organs and the major vessels; field data TissueNames names each label after Gabriel et al. 1996; a second output holds landmarks (hands, feet, vertex...).">
        Output 0: vtkImageData with point scalars Tissue and field data TissueNames. Output 1:
        landmarks (vtkPolyData, point data Name).
      </Documentation>
      <OutputPort name="Labels" index="0"/>
      <OutputPort name="Landmarks" index="1"/>
      <DoubleVectorProperty name="Height" command="SetHeight" number_of_elements="1" default_values="1750">
        <DoubleRangeDomain name="range" min="500" max="2500"/>
        <Documentation>Stature [mm].</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GirthScale" command="SetGirthScale" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.5" max="2"/>
        <Documentation>Multiplies every transverse size.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Spacing" command="SetSpacing" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0.5" max="20"/>
        <Documentation>Voxel size [mm].</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="pamtk"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
