find_package(GTest REQUIRED)
include(GoogleTest)

set(PAMTK_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data")
set(PAMTK_TEST_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${PAMTK_TEST_OUTPUT_DIR}")

# Synthetic centerlines with a known graph (also used by Benchmarks/).
add_library(pamtkTestingSupport STATIC Cxx/SyntheticCenterlines.cxx Cxx/OpenBFComparison.cxx)
target_include_directories(pamtkTestingSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Cxx")
target_link_libraries(pamtkTestingSupport PUBLIC pamtkGraphCore pamtkHemodynamicsCore)

# Core unit tests: plain C++, no VTK (these also run under PAMTK_SANITIZE).
add_executable(pamtkCoreTests Cxx/TestCenterlineGraphCore.cxx Cxx/TestGraphMesherCore.cxx)
target_link_libraries(pamtkCoreTests PRIVATE pamtkTestingSupport GTest::gtest_main)
gtest_discover_tests(pamtkCoreTests PROPERTIES LABELS core)

add_executable(pamtkHemodynamicsCoreTests Cxx/TestNetworkHemodynamicsCore.cxx)
target_link_libraries(pamtkHemodynamicsCoreTests PRIVATE pamtkHemodynamicsCore GTest::gtest_main)
gtest_discover_tests(pamtkHemodynamicsCoreTests PROPERTIES LABELS core)
add_executable(pamtkOpenBFBenchmarkTests Cxx/TestOpenBFBenchmarks.cxx)
target_link_libraries(pamtkOpenBFBenchmarkTests PRIVATE pamtkTestingSupport GTest::gtest_main)
target_compile_definitions(pamtkOpenBFBenchmarkTests PRIVATE PAMTK_TEST_DATA_DIR="${PAMTK_TEST_DATA_DIR}")
gtest_discover_tests(pamtkOpenBFBenchmarkTests PROPERTIES LABELS core)

add_executable(pamtkMeshingCoreTests Cxx/TestLabelImageMesherCore.cxx Cxx/TestSurfaceLayerCore.cxx)
target_link_libraries(pamtkMeshingCoreTests PRIVATE pamtkMeshingCore GTest::gtest_main)
target_compile_definitions(pamtkMeshingCoreTests PRIVATE PAMTK_TEST_DATA_DIR="${PAMTK_TEST_DATA_DIR}")
gtest_discover_tests(pamtkMeshingCoreTests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

add_executable(pamtkBioimpedanceCoreTests Cxx/TestTissuePropertiesCore.cxx
  Cxx/TestBioimpedanceFEMCore.cxx)
target_link_libraries(pamtkBioimpedanceCoreTests PRIVATE pamtkBioimpedanceCore GTest::gtest_main)
target_compile_definitions(pamtkBioimpedanceCoreTests PRIVATE PAMTK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PAMTK_TEST_OUTPUT_DIR="${PAMTK_TEST_OUTPUT_DIR}")
gtest_discover_tests(pamtkBioimpedanceCoreTests PROPERTIES LABELS core)

add_executable(pamtkCenterlinesCoreTests Cxx/TestVoronoiCenterlinesCore.cxx)
target_link_libraries(pamtkCenterlinesCoreTests PRIVATE pamtkCenterlinesCore GTest::gtest_main)
gtest_discover_tests(pamtkCenterlinesCoreTests PROPERTIES LABELS core)

add_executable(pamtkPersonalizationCoreTests Cxx/TestPersonalizationCore.cxx)
target_link_libraries(pamtkPersonalizationCoreTests PRIVATE pamtkPersonalizationCore GTest::gtest_main)
gtest_discover_tests(pamtkPersonalizationCoreTests PROPERTIES LABELS core)

# The VTK adapters on real data.
add_executable(pamtkFilterTests Cxx/TestCenterlineGraphFilters.cxx Cxx/TestNetworkHemodynamicsFilter.cxx
  Cxx/TestLabelImageTetrahedralMesherFilter.cxx Cxx/TestReferenceBodySource.cxx
  Cxx/TestSurfaceLayerExtrusionFilter.cxx Cxx/TestBioimpedanceSolverFilter.cxx
  Cxx/TestPersonalizationFilters.cxx Cxx/TestVoronoiCenterlinesFilter.cxx
  Cxx/TestVesselSegmentationFilter.cxx)
target_link_libraries(pamtkFilterTests PRIVATE pamtk::Filters pamtkTestingSupport
  pamtkBioimpedanceCore VTK::IOXML VTK::CommonCore VTK::FiltersCore VTK::FiltersVerdict
  VTK::FiltersGeometry VTK::FiltersGeneral VTK::FiltersSources VTK::ImagingMorphological VTK::IOGeometry
  VTK::IOImage GTest::gtest_main)
target_compile_definitions(pamtkFilterTests PRIVATE
  PAMTK_TEST_DATA_DIR="${PAMTK_TEST_DATA_DIR}" PAMTK_TEST_OUTPUT_DIR="${PAMTK_TEST_OUTPUT_DIR}"
  PAMTK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(pamtkFilterTests PROPERTIES LABELS vtk)

set(PAMTK_PYTHONPATH "${CMAKE_BINARY_DIR}/${PAMTK_PYTHON_SITE}")
if(PAMTK_WRAP_PYTHON)
  add_test(NAME python.pytest
    COMMAND "${PAMTK_PYTHON_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/Python")
  set_tests_properties(python.pytest PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${PAMTK_PYTHONPATH};PAMTK_TEST_DATA_DIR=${PAMTK_TEST_DATA_DIR};PAMTK_TEST_OUTPUT_DIR=${PAMTK_TEST_OUTPUT_DIR}")
endif()

if(PAMTK_BUILD_PARAVIEW_PLUGIN)
  add_test(NAME paraview.pvbatch
    COMMAND "${PAMTK_PVBATCH}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/test_plugin.py"
      "${PAMTK_PARAVIEW_PLUGIN_FILE}" "${PAMTK_TEST_DATA_DIR}")
  set_tests_properties(paraview.pvbatch PROPERTIES LABELS paraview
    ENVIRONMENT "PYTHONPATH=${PAMTK_PARAVIEW_PYTHONPATH}")
endif()

# Formatting: the sources follow .clang-format (VTK's style).
find_program(PAMTK_CLANG_FORMAT NAMES clang-format clang-format-14)
if(PAMTK_CLANG_FORMAT)
  file(GLOB_RECURSE pamtk_formatted_sources CONFIGURE_DEPENDS
    "${CMAKE_SOURCE_DIR}/Filters/*.h" "${CMAKE_SOURCE_DIR}/Filters/*.cxx"
    "${CMAKE_SOURCE_DIR}/Testing/Cxx/*.h" "${CMAKE_SOURCE_DIR}/Testing/Cxx/*.cxx"
    "${CMAKE_SOURCE_DIR}/Examples/*.cxx" "${CMAKE_SOURCE_DIR}/Benchmarks/*.cxx")
  add_test(NAME format.clang-format
    COMMAND "${PAMTK_CLANG_FORMAT}" --dry-run -Werror ${pamtk_formatted_sources}
    WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}")
  set_tests_properties(format.clang-format PROPERTIES LABELS format)
endif()
