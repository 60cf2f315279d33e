<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="ICRPPhantomReader" class="vtkICRPPhantomReader" label="ICRP Phantom Reader">
      <Documentation
        short_help="Reads an ICRP Publication 110 adult reference phantom (AM or AF)."
        long_help="Reads the ICRP 110 voxel phantoms from a user's own copy: one of the per-slice files AM_slice*.g4dat / AF_slice*.g4dat (the whole folder is read) or the single-file array AM.dat / AF.dat; the organ table AM_organs.dat / AF_organs.dat is found beside them or in ICRP's layout (../P110_data_V1.2/AM/). Output: vtkImageData on the published grid (LPS, mm) with OrganId point scalars (field data OrganNames, TissueNames by organ id), or Tissue labels with MergeTissues (TissueNames by label).">
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>A slice file (its folder is read) or AM.dat / AF.dat.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="Phantom" command="SetPhantom" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>AM or AF; empty: told by the files' names.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="OrganFileName" command="SetOrganFileName" number_of_elements="1" default_values="" panel_visibility="advanced">
        <FileListDomain name="files"/>
        <Documentation>The organ table (AM_organs.dat / AF_organs.dat); empty: found beside the data or in ICRP's layout.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="OrganTissueFileName" command="SetOrganTissueFileName" number_of_elements="1" default_values="" panel_visibility="advanced">
        <FileListDomain name="files"/>
        <Documentation>A tab-separated OrganId, Tissue table; empty: pamtk's shipped table (Gabriel et al. 1996 tissues).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="MergeTissues" command="SetMergeTissues" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Label voxels by tissue (organs merged) instead of organ id.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemoveSkin" command="SetRemoveSkin" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Take the phantom's one-voxel skin out (the body ends at the tissue under it), for a chain that puts the paper's prism skin layer on the body with SurfaceLayerExtrusion.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="g4dat dat" file_description="ICRP 110 phantom"/>
        <ShowInMenu category="pamtk"/>
      </Hints>
      <PropertyGroup label="Tables">
        <Property name="OrganFileName"/>
        <Property name="OrganTissueFileName"/>
        <Property name="MergeTissues"/>
        <Property name="RemoveSkin"/>
      </PropertyGroup>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
