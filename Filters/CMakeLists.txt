# The pamtk::Filters module, declared by the top-level vtk.module (Filters/vtk.module links to
# it: vtk_module_build adds the folder of a module file as a subdirectory, so the module file is
# scanned here, beside the sources, as vtk-dicom does).
#
# Each area lists its VTK adapters (CLASSES) and its plain C++ core (Core/, no VTK types).
set(pamtk_graph_classes
  Graph/vtkCenterlineGraphBuilder
  Graph/vtkCenterlineGraphMesher
  Graph/vtkVoronoiCenterlines)
set(pamtk_graph_core_sources
  Graph/Core/Geometry.cxx
  Graph/Core/TubeIndex.cxx
  Graph/Core/CenterlineGraph.cxx
  Graph/Core/GraphMesher.cxx)
set(pamtk_graph_core_headers
  Graph/Core/Geometry.h
  Graph/Core/TubeIndex.h
  Graph/Core/CenterlineGraph.h
  Graph/Core/GraphMesher.h)

find_package(yaml-cpp REQUIRED) # openBF models
set(pamtk_hemodynamics_core_sources
  Hemodynamics/Core/NetworkModel.cxx
  Hemodynamics/Core/NetworkSolver.cxx
  Hemodynamics/Core/PeriodicSimulation.cxx
  Hemodynamics/Core/OpenBFModel.cxx)
set(pamtk_hemodynamics_core_headers
  Hemodynamics/Core/WallLaw.h
  Hemodynamics/Core/NetworkModel.h
  Hemodynamics/Core/NetworkSolver.h
  Hemodynamics/Core/PeriodicSimulation.h
  Hemodynamics/Core/OpenBFModel.h)

set(pamtk_hemodynamics_classes
  Hemodynamics/vtkNetworkHemodynamics)
set(pamtk_meshing_classes
  Meshing/vtkLabelImageTetrahedralMesher
  Meshing/vtkSurfaceLayerExtrusion
  Meshing/vtkTetrahedralMeshQuality
  Meshing/vtkCGALImageReader
  Meshing/vtkAssignTissueNames)
set(pamtk_sources_classes
  Sources/vtkReferenceBodySource)
set(pamtk_bioimpedance_classes
  Bioimpedance/vtkBioimpedanceSolver)
set(pamtk_segmentation_classes
  Segmentation/vtkVesselSegmentation)
set(pamtk_anatomy_classes
  Anatomy/vtkICRPPhantomReader)
set(pamtk_personalization_classes
  Personalization/vtkPiecewiseAffineImageWarp
  Personalization/vtkAnthropometricScaling)

vtk_module_add_module(pamtk::Filters
  CLASSES ${pamtk_graph_classes} ${pamtk_hemodynamics_classes} ${pamtk_meshing_classes}
    ${pamtk_sources_classes} ${pamtk_bioimpedance_classes} ${pamtk_personalization_classes}
    ${pamtk_segmentation_classes} ${pamtk_anatomy_classes}
  SOURCES ${pamtk_graph_core_sources} ${pamtk_hemodynamics_core_sources}
  PRIVATE_HEADERS ${pamtk_graph_core_headers} ${pamtk_hemodynamics_core_headers}
    Meshing/pamtkLabelArrays.h Common/pamtkInputChecks.h)
# The meshing core (CGAL) is linked as its own static library: compiled once.
vtk_module_link(pamtk::Filters PRIVATE yaml-cpp pamtkMeshingCore pamtkSourcesCore
  pamtkBioimpedanceCore pamtkPersonalizationCore pamtkCenterlinesCore
  pamtkSegmentationCore pamtkAnatomyCore)
vtk_module_include(pamtk::Filters
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Graph>"
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Hemodynamics>"
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Meshing>"
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Sources>"
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Bioimpedance>"
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Personalization>"
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Segmentation>"
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Anatomy>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Common" "${CMAKE_CURRENT_SOURCE_DIR}/Graph/Core" "${CMAKE_CURRENT_SOURCE_DIR}/Hemodynamics/Core"
    "${CMAKE_CURRENT_SOURCE_DIR}/Meshing/Core" "${CMAKE_CURRENT_SOURCE_DIR}/Sources/Core"
    "${CMAKE_CURRENT_SOURCE_DIR}/Bioimpedance/Core" "${CMAKE_CURRENT_SOURCE_DIR}/Personalization/Core"
    "${CMAKE_CURRENT_SOURCE_DIR}/Segmentation/Core" "${CMAKE_CURRENT_SOURCE_DIR}/Anatomy/Core")
vtk_module_set_properties(pamtk::Filters CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)

add_library(pamtkHemodynamicsCore STATIC ${pamtk_hemodynamics_core_sources})
target_include_directories(pamtkHemodynamicsCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Hemodynamics/Core")
target_link_libraries(pamtkHemodynamicsCore PRIVATE yaml-cpp)
set_target_properties(pamtkHemodynamicsCore PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)

# Body meshing core: CGAL Mesh_3 on labeled images (header-only CGAL; ImageIO brings zlib),
# TBB for the parallel mesher, ITK for CGAL's label weights (a Gaussian of each label).
find_package(CGAL REQUIRED COMPONENTS ImageIO)
find_package(TBB REQUIRED)
include(CGAL_TBB_support)
find_package(ITK REQUIRED COMPONENTS ITKCommon ITKSmoothing ITKThresholding ITKImageIntensity)
include(CGAL_ITK_support)
set(pamtk_meshing_core_sources
  Meshing/Core/LabelComponents.cxx
  Meshing/Core/LabelImageMesher.cxx
  Meshing/Core/LabelImageMesherSequential.cxx
  Meshing/Core/LabelImageMesherParallel.cxx
  Meshing/Core/LabelImageWeights.cxx
  Meshing/Core/SurfaceLayer.cxx)
set(pamtk_meshing_core_headers
  Meshing/Core/LabelComponents.h
  Meshing/Core/LabelImageMesher.h
  Meshing/Core/LabelImageMesherImpl.h
  Meshing/Core/LabelImageMesherModes.h
  Meshing/Core/SurfaceLayer.h)
add_library(pamtkMeshingCore STATIC ${pamtk_meshing_core_sources})
target_include_directories(pamtkMeshingCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Meshing/Core")
target_link_libraries(pamtkMeshingCore PRIVATE CGAL::CGAL CGAL::CGAL_ImageIO CGAL::TBB_support
  CGAL::ITK_support)
set_target_properties(pamtkMeshingCore PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)
if(PAMTK_SANITIZE)
  # CGAL 5.5's parallel refinement copies a Mesher_level Zone whose locate_type it leaves
  # uninitialized when a cell lock fails (Triangulation_mesher_level_traits_3.h:62), which
  # UBSan's enum check reports at random, depending on thread timing. The value is never used
  # on that path; the check stays on everywhere else.
  set_source_files_properties(Meshing/Core/LabelImageMesherParallel.cxx PROPERTIES
    COMPILE_OPTIONS "-fno-sanitize=enum")
endif()

# A data file compiled into a library: `template` (a .cxx.in with @variable@) configured into
# the build folder's `output` with the file's text, configured again when the file changes.
function(pamtk_embed_text variable file template output)
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/${file}" ${variable})
  configure_file("${template}" "${CMAKE_CURRENT_BINARY_DIR}/${output}" @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${file}")
endfunction()

# Bioimpedance core: tissue properties (Gabriel et al. 1996 Cole-Cole), the P1 FEM (Eigen for
# the element algebra) and its COCG solver preconditioned by hypre's BoomerAMG (Debian's
# libhypre-dev, built on MPI; one process here).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS C)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)
pamtk_embed_text(PAMTK_COLECOLE_TABLE Bioimpedance/Data/gabriel1996_colecole.tsv
  Bioimpedance/Core/ShippedTissueTable.cxx.in ShippedTissueTable.cxx)
add_library(pamtkBioimpedanceCore STATIC Bioimpedance/Core/TissueProperties.cxx
  "${CMAKE_CURRENT_BINARY_DIR}/ShippedTissueTable.cxx"
  Bioimpedance/Core/BioimpedanceFEM.cxx Bioimpedance/Core/AlgebraicMultigrid.cxx)
target_include_directories(pamtkBioimpedanceCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Bioimpedance/Core")
target_include_directories(pamtkBioimpedanceCore PRIVATE "${HYPRE_INCLUDE_DIR}")
target_link_libraries(pamtkBioimpedanceCore PRIVATE Eigen3::Eigen TBB::tbb "${HYPRE_LIBRARY}" MPI::MPI_C)
# The C API only (Open MPI's mpi.h would pull in its deprecated C++ bindings otherwise).
target_compile_definitions(pamtkBioimpedanceCore PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
set_target_properties(pamtkBioimpedanceCore PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)

# Reference anatomy: the ICRP 110 phantoms' readers and the shipped organ -> tissue table
# (embedded as the tissue table is; pamtk ships no phantom data).
pamtk_embed_text(PAMTK_ICRP_TISSUE_TABLE Anatomy/Data/icrp110_organ_tissues.tsv
  Anatomy/Core/ShippedOrganTissues.cxx.in ShippedOrganTissues.cxx)
add_library(pamtkAnatomyCore STATIC Anatomy/Core/ICRPPhantom.cxx
  "${CMAKE_CURRENT_BINARY_DIR}/ShippedOrganTissues.cxx")
target_include_directories(pamtkAnatomyCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Anatomy/Core")
set_target_properties(pamtkAnatomyCore PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)

# The reference body (plain C++; it fills a meshing::LabelImage).
add_library(pamtkSourcesCore STATIC Sources/Core/ReferenceBody.cxx)
target_include_directories(pamtkSourcesCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Sources/Core"
  "${CMAKE_CURRENT_SOURCE_DIR}/Meshing/Core")
set_target_properties(pamtkSourcesCore PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)

# Personalization core: per-plane piecewise affine maps on CGAL's 2D Delaunay triangulation,
# the blend between planes on their overlay (CGAL's constrained triangulation), untangled with
# LBFGS++ (Debian's liblbfgspp-dev, header-only, on Eigen), warps over TBB.
find_path(LBFGSPP_INCLUDE_DIR LBFGS.h REQUIRED)
add_library(pamtkPersonalizationCore STATIC Personalization/Core/PlaneMap.cxx
  Personalization/Core/Untangle.cxx Personalization/Core/PlaneBlend.cxx
  Personalization/Core/PlaneWarp.cxx Personalization/Core/PartScaling.cxx)
target_include_directories(pamtkPersonalizationCore PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}/Personalization/Core")
target_include_directories(pamtkPersonalizationCore PRIVATE "${LBFGSPP_INCLUDE_DIR}")
target_link_libraries(pamtkPersonalizationCore PUBLIC TBB::tbb PRIVATE CGAL::CGAL Eigen3::Eigen)
set_target_properties(pamtkPersonalizationCore PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)

# Vessel segmentation (ITK: region growing, distance map, threshold level set), its own static
# library (ITK's headers only here).
find_package(ITK REQUIRED COMPONENTS ITKCommon ITKRegionGrowing ITKDistanceMap ITKLevelSets ITKFastMarching
  ITKConnectedComponents
  ITKImageIntensity ITKThresholding)
add_library(pamtkSegmentationCore STATIC Segmentation/Core/VesselSegmentation.cxx)
target_include_directories(pamtkSegmentationCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Segmentation/Core")
target_include_directories(pamtkSegmentationCore PRIVATE ${ITK_INCLUDE_DIRS})
target_link_libraries(pamtkSegmentationCore PRIVATE ${ITK_LIBRARIES})
set_target_properties(pamtkSegmentationCore PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)
if(PAMTK_SANITIZE)
  # ITK 5.2's ScanlineFilterCommon (under SignedMaurerDistanceMap's BinaryContourImageFilter and
  # ConnectedComponentImageFilter) builds a neighbourhood iterator on an unallocated 2D image and
  # offsets its null buffer (itkConstNeighborhoodIterator.hxx:705), which UBSan's pointer-overflow
  # check reports (seen in CI); the pointer is never dereferenced. Off for this TU only.
  set_source_files_properties(Segmentation/Core/VesselSegmentation.cxx PROPERTIES
    COMPILE_OPTIONS "-fno-sanitize=pointer-overflow")
endif()

# Voronoi centerlines (Graph area): CGAL's 3D Delaunay tetrahedralization and point-in-surface
# test, in their own static library so the graph core stays dependency-free.
add_library(pamtkCenterlinesCore STATIC Graph/Core/VoronoiCenterlines.cxx)
target_include_directories(pamtkCenterlinesCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Graph/Core")
target_link_libraries(pamtkCenterlinesCore PRIVATE CGAL::CGAL)
set_target_properties(pamtkCenterlinesCore PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)

# The core as a plain C++ library as well, for unit tests without VTK (and the sanitizers).
add_library(pamtkGraphCore STATIC ${pamtk_graph_core_sources})
target_include_directories(pamtkGraphCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Graph/Core")
set_target_properties(pamtkGraphCore PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)
