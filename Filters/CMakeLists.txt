# The pamtk::Filters module (Filters/vtk.module: vtk_module_build adds the folder of a module
# file as a subdirectory, so the module file lives here, beside the sources, as vtk-dicom's).
#
# Each area lists its VTK adapters (CLASSES) and its plain C++ core (Core/, no VTK types), a
# static library of its own compiled once and linked into the module, the unit tests and the
# benchmarks. Common/Core is the cores' shared header layer (grid, tet mesh, vec3, physical
# constants, body parts, electrode tissues); Common/ the adapters' conversion layer.

# pamtk_add_core(NAME SOURCES ... [PUBLIC_LINK ...] [PRIVATE_LINK ...] [INCLUDE_DIRS ...]
#   [PRIVATE_INCLUDE_DIRS ...] [DEFINITIONS ...]): a core's static library, position independent
# (it goes into the shared module), C++17, with its own folder and Common/Core on its public
# include path. The cores have no VTK, so the ParaView plugin's pass (a second compile of the
# module against ParaView's VTK) links the main build's cores, imported from the file
# PAMTK_PREBUILT_CORES, instead of compiling them again.
function(pamtk_add_core name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" ""
    "SOURCES;PUBLIC_LINK;PRIVATE_LINK;INCLUDE_DIRS;PRIVATE_INCLUDE_DIRS;DEFINITIONS")
  set_property(GLOBAL APPEND PROPERTY PAMTK_CORES ${name})
  if(PAMTK_PREBUILT_CORES)
    return()
  endif()
  add_library(${name} STATIC ${arg_SOURCES})
  target_link_libraries(${name} PUBLIC pamtkCommonCore ${arg_PUBLIC_LINK} PRIVATE ${arg_PRIVATE_LINK})
  target_include_directories(${name} PUBLIC ${arg_INCLUDE_DIRS} PRIVATE ${arg_PRIVATE_INCLUDE_DIRS})
  target_compile_definitions(${name} PRIVATE ${arg_DEFINITIONS})
  set_target_properties(${name} PROPERTIES
    CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)
endfunction()

if(PAMTK_PREBUILT_CORES)
  include("${PAMTK_PREBUILT_CORES}")
else()
  add_library(pamtkCommonCore INTERFACE)
  target_include_directories(pamtkCommonCore INTERFACE
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Common/Core>")
endif()
set(pamtk_graph_classes
  Graph/vtkCenterlineGraphBuilder
  Graph/vtkCenterlineGraphMesher
  Graph/vtkVoronoiCenterlines)
set(pamtk_graph_core_sources
  Graph/Core/Geometry.cxx
  Graph/Core/TubeIndex.cxx
  Graph/Core/CenterlineGraph.cxx
  Graph/Core/GraphMesher.cxx)

find_package(yaml-cpp REQUIRED) # openBF models
set(pamtk_hemodynamics_core_sources
  Hemodynamics/Core/NetworkModel.cxx
  Hemodynamics/Core/NetworkSolver.cxx
  Hemodynamics/Core/ImplicitNetworkScheme.cxx
  Hemodynamics/Core/PeriodicSimulation.cxx
  Hemodynamics/Core/OpenBFModel.cxx
  Hemodynamics/Core/GraphNetwork.cxx
  Hemodynamics/Core/SvOneDDeck.cxx)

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
  SOURCES Common/pamtkTetMeshConversion.cxx Common/pamtkImageConversion.cxx
    Common/pamtkLandmarkConversion.cxx Common/pamtkPieceGathering.cxx
  PRIVATE_HEADERS Common/pamtkLabelArrays.h Common/pamtkInputChecks.h Common/pamtkFieldValues.h
    Common/pamtkTetMeshConversion.h Common/pamtkImageConversion.h Common/pamtkLandmarkConversion.h
    Common/pamtkPieceGathering.h)
# The meshing core (CGAL) is linked as its own static library: compiled once.
vtk_module_link(pamtk::Filters PRIVATE pamtkCommonCore pamtkGraphCore pamtkHemodynamicsCore
  pamtkMeshingCore pamtkSourcesCore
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
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Common")
vtk_module_set_properties(pamtk::Filters CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)

# The implicit network scheme: its Jacobian in an Eigen sparse matrix, factored by SuiteSparse's
# KLU (libsuitesparse-dev). Eigen is the bioimpedance FEM's too (below).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)
pamtk_add_core(pamtkHemodynamicsCore SOURCES ${pamtk_hemodynamics_core_sources}
  INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/Hemodynamics/Core"
  PRIVATE_LINK yaml-cpp Eigen3::Eigen "${KLU_LIBRARY}"
  PRIVATE_INCLUDE_DIRS "${KLU_INCLUDE_DIR}")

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
  Meshing/Core/MeshQuality.cxx
  Meshing/Core/TetImprovement.cxx
  Meshing/Core/LabelImageMesherSequential.cxx
  Meshing/Core/LabelImageMesherParallel.cxx
  Meshing/Core/LabelImageWeights.cxx
  Meshing/Core/SurfaceLayer.cxx)
pamtk_add_core(pamtkMeshingCore SOURCES ${pamtk_meshing_core_sources}
  INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/Meshing/Core"
  PRIVATE_LINK CGAL::CGAL CGAL::CGAL_ImageIO CGAL::TBB_support CGAL::ITK_support)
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
# the element algebra) and its Krylov solvers preconditioned by hypre's BoomerAMG (Debian's
# libhypre-dev, built on MPI), on one process or distributed over MPI ranks (METIS 5.1,
# libmetis-dev, splits the mesh's points among them).
find_package(MPI REQUIRED COMPONENTS C)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
pamtk_embed_text(PAMTK_COLECOLE_TABLE Bioimpedance/Data/gabriel1996_colecole.tsv
  Bioimpedance/Core/ShippedTissueTable.cxx.in ShippedTissueTable.cxx)
pamtk_add_core(pamtkBioimpedanceCore SOURCES Bioimpedance/Core/TissueProperties.cxx
  "${CMAKE_CURRENT_BINARY_DIR}/ShippedTissueTable.cxx"
  Bioimpedance/Core/BioimpedanceFEM.cxx Bioimpedance/Core/AlgebraicMultigrid.cxx
  Bioimpedance/Core/ImpedanceSweep.cxx Bioimpedance/Core/FrequencyGroups.cxx
  Bioimpedance/Core/ProcessGroup.cxx Bioimpedance/Core/DistributedRows.cxx
  Bioimpedance/Core/MeshPartition.cxx
  INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/Bioimpedance/Core"
  PRIVATE_LINK Eigen3::Eigen TBB::tbb "${HYPRE_LIBRARY}" "${METIS_LIBRARY}" MPI::MPI_C CGAL::CGAL
  PRIVATE_INCLUDE_DIRS "${HYPRE_INCLUDE_DIR}" "${METIS_INCLUDE_DIR}"
  # The C API only (Open MPI's mpi.h would pull in its deprecated C++ bindings otherwise).
  DEFINITIONS OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)

# Reference anatomy: the ICRP 110 phantoms' readers and the shipped organ -> tissue table
# (embedded as the tissue table is; pamtk ships no phantom data).
pamtk_embed_text(PAMTK_ICRP_TISSUE_TABLE Anatomy/Data/icrp110_organ_tissues.tsv
  Anatomy/Core/ShippedOrganTissues.cxx.in ShippedOrganTissues.cxx)
pamtk_add_core(pamtkAnatomyCore SOURCES Anatomy/Core/ICRPPhantom.cxx
  "${CMAKE_CURRENT_BINARY_DIR}/ShippedOrganTissues.cxx"
  INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/Anatomy/Core")

# The reference body (plain C++; it fills a meshing::LabelImage).
pamtk_add_core(pamtkSourcesCore SOURCES Sources/Core/ReferenceBody.cxx
  INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/Sources/Core" "${CMAKE_CURRENT_SOURCE_DIR}/Meshing/Core")

# Personalization core: per-plane piecewise affine maps on CGAL's 2D Delaunay triangulation,
# the blend between planes on their overlay (CGAL's constrained triangulation), untangled with
# LBFGS++ (Debian's liblbfgspp-dev, header-only, on Eigen), warps over TBB.
find_path(LBFGSPP_INCLUDE_DIR LBFGS.h REQUIRED)
pamtk_add_core(pamtkPersonalizationCore SOURCES Personalization/Core/PlaneMap.cxx
  Personalization/Core/Untangle.cxx Personalization/Core/PlaneBlend.cxx
  Personalization/Core/PlaneWarp.cxx Personalization/Core/PartScaling.cxx
  INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/Personalization/Core"
  PUBLIC_LINK TBB::tbb PRIVATE_LINK CGAL::CGAL Eigen3::Eigen
  PRIVATE_INCLUDE_DIRS "${LBFGSPP_INCLUDE_DIR}")

# Vessel segmentation (ITK: region growing, distance map, threshold level set), its own static
# library (ITK's headers only here).
find_package(ITK REQUIRED COMPONENTS ITKCommon ITKRegionGrowing ITKDistanceMap ITKLevelSets ITKFastMarching
  ITKConnectedComponents
  ITKImageIntensity ITKThresholding)
pamtk_add_core(pamtkSegmentationCore SOURCES Segmentation/Core/VesselSegmentation.cxx
  INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/Segmentation/Core" PRIVATE_LINK ${ITK_LIBRARIES}
  PRIVATE_INCLUDE_DIRS ${ITK_INCLUDE_DIRS})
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
pamtk_add_core(pamtkCenterlinesCore SOURCES Graph/Core/VoronoiCenterlines.cxx
  INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/Graph/Core" PRIVATE_LINK CGAL::CGAL)

# The vascular graph core (plain C++, no dependency).
pamtk_add_core(pamtkGraphCore SOURCES ${pamtk_graph_core_sources}
  INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/Graph/Core")

# The cores for the plugin's pass (Wrapping/ParaView): exported from the main build's tree.
get_property(pamtk_cores GLOBAL PROPERTY PAMTK_CORES)
set(PAMTK_CORE_TARGETS ${pamtk_cores} CACHE INTERNAL "pamtk's core libraries")
if(NOT PAMTK_PREBUILT_CORES AND NOT PAMTK_PARAVIEW_PLUGIN_PASS)
  export(TARGETS pamtkCommonCore ${pamtk_cores} FILE "${CMAKE_BINARY_DIR}/pamtk-cores.cmake")
endif()
