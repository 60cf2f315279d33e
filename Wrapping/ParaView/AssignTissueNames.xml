<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="AssignTissueNames" class="vtkAssignTissueNames" label="Assign Tissue Names">
      <Documentation
        short_help="Names the labels of a labeled image from a label -> tissue table."
        long_help="Puts field data TissueNames (indexed by label) on a labeled image from a table with columns Label and Tissue, e.g. a CSV file with the header Label,Tissue read by the CSV reader.">
        Every label of the image must have a row; names as in Gabriel et al. 1996 for the
        bioimpedance. The output is the image with field data TissueNames.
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
      <InputProperty name="TissueTable" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <Documentation>The label -> tissue table: columns Label and Tissue.</Documentation>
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
      <Hints>
        <ShowInMenu category="pamtk"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
