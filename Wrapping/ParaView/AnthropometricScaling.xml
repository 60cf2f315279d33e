<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="AnthropometricScaling" class="vtkAnthropometricScaling" label="Anthropometric Scaling">
      <Documentation
        short_help="Scales a labeled reference body part by part to a patient's heights and widths."
        long_help="Cuts the body along z into parts (default: feet, shanks, thighs, pelvis, trunk, neck, head by Drillis-Contini proportions) and scales each part's height and widths, width factors blended across borders.">
        PatientParts: height, width factor x, width factor y for each of the seven default parts
        (feet first), or none. Parts: reference bottom, top, patient height, width factors x, y
        for user parts instead.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>The labeled reference body (z the body axis, feet low).</Documentation>
      </InputProperty>
      <StringVectorProperty name="ArrayName" panel_visibility="advanced" command="SetArrayName" number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The label array (the point arrays of the input).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="PatientParts" command="AddPatientPart" clean_command="RemoveAllPatientParts"
                            repeat_command="1" number_of_elements_per_command="3" number_of_elements="0" use_index="0">
        <Documentation>Per default part (feet, shanks, thighs, pelvis, trunk, neck, head): patient height, width factors x and y.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Parts" command="AddPart" clean_command="RemoveAllParts"
                            repeat_command="1" number_of_elements_per_command="5" number_of_elements="0" use_index="0">
        <Documentation>User parts: reference bottom and top z, patient height, width factors x and y.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseBodyCentroid" panel_visibility="advanced" command="SetUseBodyCentroid" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Scale widths about the body's centroid (x, y); off: about BodyAxis.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BodyAxis" panel_visibility="advanced" command="SetBodyAxis" number_of_elements="2" default_values="0 0">
        <Documentation>The axis (x, y) widths scale about when UseBodyCentroid is off.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BlendLength" panel_visibility="advanced" command="SetBlendLength" number_of_elements="1" default_values="20">
        <Documentation>Length over which width factors change at a part border (image units).</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Patient">
        <Property name="PatientParts"/>
        <Property name="Parts"/>
      </PropertyGroup>
      <PropertyGroup label="Body axis">
        <Property name="UseBodyCentroid"/>
        <Property name="BodyAxis"/>
        <Property name="BlendLength"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="pamtk"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
