# The ParaView plugin. Debian's ParaView 5.11 bundles its own VTK (libvtk*-pv5.11), so the
# plugin is a second compile of the module's adapters against ParaView (the cores, which have no
# VTK, are the main build's, imported from pamtk-cores.cmake): the main build runs
# this source tree again as an external project with PAMTK_PARAVIEW_PLUGIN_PASS=ON, where the
# top-level CMakeLists builds only the plugin (see ARCHITECTURE.md for the prefix it needs).
if(PAMTK_PARAVIEW_PLUGIN_PASS)
  paraview_add_plugin(pamtk
    VERSION "${PROJECT_VERSION}"
    MODULES pamtk::Filters
    MODULE_FILES "${CMAKE_SOURCE_DIR}/Filters/vtk.module"
    SERVER_MANAGER_XML
      CenterlineGraphBuilder.xml
      CenterlineGraphMesher.xml
      NetworkHemodynamics.xml
      LabelImageTetrahedralMesher.xml
      ReferenceBodySource.xml
      SurfaceLayerExtrusion.xml
      TetrahedralMeshQuality.xml
      CGALImageReader.xml
      AssignTissueNames.xml
      BioimpedanceSolver.xml
      PiecewiseAffineImageWarp.xml
      AnthropometricScaling.xml
      VoronoiCenterlines.xml
      VesselSegmentation.xml
      ICRPPhantomReader.xml
      SvOneDSolverDeckReader.xml
    XML_DOCUMENTATION OFF)
  return()
endif()

if(NOT EXISTS "${PAMTK_PARAVIEW_PREFIX}/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-${PAMTK_PARAVIEW_VERSION}/paraview-config.cmake")
  message(FATAL_ERROR "No ParaView prefix at ${PAMTK_PARAVIEW_PREFIX}: run scripts/setup.sh "
    "(it unpacks python3-paraview and builds the prefix), or set PAMTK_BUILD_PARAVIEW_PLUGIN=OFF.")
endif()

include(ExternalProject)
set(pamtk_plugin_binary_dir "${CMAKE_BINARY_DIR}/paraview-plugin")
ExternalProject_Add(pamtk_paraview_plugin
  SOURCE_DIR "${CMAKE_SOURCE_DIR}"
  BINARY_DIR "${pamtk_plugin_binary_dir}"
  CMAKE_GENERATOR "${CMAKE_GENERATOR}"
  CMAKE_ARGS
    -DPAMTK_PARAVIEW_PLUGIN_PASS=ON
    -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DCMAKE_PREFIX_PATH=${PAMTK_PARAVIEW_PREFIX}
    -DParaView_DIR=${PAMTK_PARAVIEW_PREFIX}/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-${PAMTK_PARAVIEW_VERSION}
    -DPAMTK_SANITIZE=OFF
    # The cores (no VTK) as the main build compiled them: only the adapters are compiled again.
    -DPAMTK_PREBUILT_CORES=${CMAKE_BINARY_DIR}/pamtk-cores.cmake
  DEPENDS ${PAMTK_CORE_TARGETS}
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON
  USES_TERMINAL_BUILD ON)

set(PAMTK_PARAVIEW_PLUGIN_FILE
  "${pamtk_plugin_binary_dir}/${CMAKE_INSTALL_LIBDIR}/paraview-${PAMTK_PARAVIEW_VERSION}/plugins/pamtk/pamtk.so" PARENT_SCOPE)
set(PAMTK_PVBATCH "/usr/bin/pvbatch" PARENT_SCOPE)
# pvbatch puts Debian's VTK 9.1 modules first on sys.path, which crashes it: ParaView's first.
set(PAMTK_PARAVIEW_PYTHONPATH "${PAMTK_PARAVIEW_PREFIX}/lib/python3/dist-packages" PARENT_SCOPE)
