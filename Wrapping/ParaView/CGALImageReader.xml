<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="CGALImageReader" class="vtkCGALImageReader" label="CGAL Image Reader">
      <Documentation
        short_help="Reads a labeled image of CGAL's ImageIO (.inr, .inr.gz)."
        long_help="Reads INRIA .inr / .inr.gz labeled images (8-bit unsigned labels), e.g. CGAL's Mesh_3 example data, as vtkImageData with point scalars Tissue.">
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The .inr or .inr.gz file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="inr inr.gz" file_description="INRIA labeled image (CGAL)"/>
        <ShowInMenu category="pamtk"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
