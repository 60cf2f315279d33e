find_package(GTest REQUIRED)
include(GoogleTest)

set(PAMTK_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data")
set(PAMTK_TEST_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${PAMTK_TEST_OUTPUT_DIR}")

# pamtk_discover_tests(TARGET LABEL LONG [properties...]): the executable's GoogleTest tests with
# the label, those matching the gtest filter LONG (the whole-body, liver and ADAN56 validations,
# minutes under the sanitizers) with the label `long` instead: the sanitizer pass (-L core|vtk)
# leaves those out, since its smaller tests run the same code paths; the release pass runs every
# test.
function(pamtk_discover_tests target label long)
  if(long)
    gtest_discover_tests(${target} TEST_FILTER "-${long}" PROPERTIES LABELS ${label} ${ARGN})
    gtest_discover_tests(${target} TEST_FILTER "${long}" PROPERTIES LABELS long ${ARGN})
  else()
    gtest_discover_tests(${target} PROPERTIES LABELS ${label} ${ARGN})
  endif()
endfunction()

# Synthetic centerlines with a known graph (also used by Benchmarks/).
add_library(pamtkTestingSupport STATIC Cxx/SyntheticCenterlines.cxx Cxx/OpenBFComparison.cxx)
target_include_directories(pamtkTestingSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Cxx")
target_link_libraries(pamtkTestingSupport PUBLIC pamtkGraphCore pamtkHemodynamicsCore)

# Core unit tests: plain C++, no VTK (these also run under PAMTK_SANITIZE).
add_executable(pamtkCoreTests Cxx/TestCenterlineGraphCore.cxx Cxx/TestGraphMesherCore.cxx)
target_link_libraries(pamtkCoreTests PRIVATE pamtkTestingSupport GTest::gtest_main)
gtest_discover_tests(pamtkCoreTests PROPERTIES LABELS core)

add_executable(pamtkHemodynamicsCoreTests Cxx/TestNetworkHemodynamicsCore.cxx
  Cxx/TestImplicitNetworkScheme.cxx)
target_link_libraries(pamtkHemodynamicsCoreTests PRIVATE pamtkHemodynamicsCore GTest::gtest_main)
gtest_discover_tests(pamtkHemodynamicsCoreTests PROPERTIES LABELS core)
add_executable(pamtkOpenBFBenchmarkTests Cxx/TestOpenBFBenchmarks.cxx)
target_link_libraries(pamtkOpenBFBenchmarkTests PRIVATE pamtkTestingSupport GTest::gtest_main)
target_compile_definitions(pamtkOpenBFBenchmarkTests PRIVATE PAMTK_TEST_DATA_DIR="${PAMTK_TEST_DATA_DIR}")
pamtk_discover_tests(pamtkOpenBFBenchmarkTests core "OpenBFBenchmark.ADAN56")

add_executable(pamtkMeshingCoreTests Cxx/TestLabelComponents.cxx Cxx/TestLabelImageMesherCore.cxx
  Cxx/TestMeshQualityCore.cxx Cxx/TestTetImprovementCore.cxx
  Cxx/TestSurfaceLayerCore.cxx)
target_link_libraries(pamtkMeshingCoreTests PRIVATE pamtkMeshingCore GTest::gtest_main)
target_compile_definitions(pamtkMeshingCoreTests PRIVATE PAMTK_TEST_DATA_DIR="${PAMTK_TEST_DATA_DIR}")
pamtk_discover_tests(pamtkMeshingCoreTests core
  "LabelImageMesher.LiverSegmentation:LabelImageMesher.PerMaterialFacetSizeRefinesOnlyThatSurface:LabelImageMesher.PerMaterialCellSize"
  DISCOVERY_TIMEOUT 60)

add_executable(pamtkBioimpedanceCoreTests Cxx/TestTissuePropertiesCore.cxx
  Cxx/TestBioimpedanceFEMCore.cxx)
find_package(MPI REQUIRED COMPONENTS C) # the distributed solve's tests use its ProcessGroup
target_link_libraries(pamtkBioimpedanceCoreTests PRIVATE pamtkBioimpedanceCore MPI::MPI_C
  GTest::gtest_main)
target_compile_definitions(pamtkBioimpedanceCoreTests PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
target_compile_definitions(pamtkBioimpedanceCoreTests PRIVATE PAMTK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PAMTK_TEST_OUTPUT_DIR="${PAMTK_TEST_OUTPUT_DIR}")
gtest_discover_tests(pamtkBioimpedanceCoreTests PROPERTIES LABELS core)
# A core test executable's gtest cases FILTER under mpirun on RANKS ranks (Open MPI as root needs
# its two variables; more ranks than cores, --oversubscribe), passing when rank 0 prints PASS. Not
# in the sanitizer pass (label mpi).
function(pamtk_add_mpi_gtest name ranks executable filter pass)
  add_test(NAME ${name} COMMAND "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} ${ranks}
    --oversubscribe $<TARGET_FILE:${executable}> --gtest_filter=${filter})
  set_tests_properties(${name} PROPERTIES LABELS mpi TIMEOUT 300
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    PASS_REGULAR_EXPRESSION "${pass}" FAIL_REGULAR_EXPRESSION "FAILED;non-zero exit code")
endfunction()
# The distributed solve on two and three ranks.
pamtk_add_mpi_gtest(DistributedSolve.TwoRanks 2 pamtkBioimpedanceCoreTests "DistributedSolve.*"
  "measured: 2 ranks")
pamtk_add_mpi_gtest(DistributedSolve.ThreeRanks 3 pamtkBioimpedanceCoreTests "DistributedSolve.*"
  "measured: 3 ranks")

add_executable(pamtkCommonCoreTests Cxx/TestCommonCores.cxx)
target_link_libraries(pamtkCommonCoreTests PRIVATE pamtkBioimpedanceCore pamtkHemodynamicsCore
  GTest::gtest_main)
gtest_discover_tests(pamtkCommonCoreTests PROPERTIES LABELS core)
# The frequency groups on two ranks (one group of both ranks, the distributed solve, and one per
# rank) and on four (also two groups of two, each group's frequencies solved distributed).
pamtk_add_mpi_gtest(FrequencyGroups.TwoRanks 2 pamtkCommonCoreTests "FrequencyGroups.*"
  "measured: 2 ranks")
pamtk_add_mpi_gtest(FrequencyGroups.FourRanks 4 pamtkCommonCoreTests "FrequencyGroups.*"
  "measured: 4 ranks, 2 groups")

add_executable(pamtkCenterlinesCoreTests Cxx/TestVoronoiCenterlinesCore.cxx)
target_link_libraries(pamtkCenterlinesCoreTests PRIVATE pamtkCenterlinesCore GTest::gtest_main)
gtest_discover_tests(pamtkCenterlinesCoreTests PROPERTIES LABELS core)

add_executable(pamtkPersonalizationCoreTests Cxx/TestPersonalizationCore.cxx)
target_link_libraries(pamtkPersonalizationCoreTests PRIVATE pamtkPersonalizationCore GTest::gtest_main)
gtest_discover_tests(pamtkPersonalizationCoreTests PROPERTIES LABELS core)

# The ICRP 110 phantoms: read from the shared copy (../shared, never copied into the
# repository), unpacked into the test output folder by a fixture that runs first.
set(PAMTK_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
  "The shared reference data (ICRP 110 phantoms in data/anatomy/icrp110)")
set(PAMTK_ICRP_ARCHIVE "${PAMTK_SHARED_DIR}/data/anatomy/icrp110/ICRPdata.tar.gz")

# svOneDSolver's decks, read from the shared copy (the explicit aorto-femoral runs and their
# speed are benchmarks: Benchmarks/BenchmarkSvOneDDecks.cxx).
add_executable(pamtkSvOneDDeckTests Cxx/TestSvOneDDecks.cxx)
target_link_libraries(pamtkSvOneDDeckTests PRIVATE pamtkHemodynamicsCore GTest::gtest_main)
target_compile_definitions(pamtkSvOneDDeckTests PRIVATE
  PAMTK_SVONED_CASES="${PAMTK_SHARED_DIR}/data/hemodynamics/svonedsolver/cases"
  PAMTK_SVONED_REFERENCE="${PAMTK_SHARED_DIR}/data/hemodynamics/svonedsolver/reference")
pamtk_discover_tests(pamtkSvOneDDeckTests core
  "SvOneDDecks.BifurcationPressureOutlets:SvOneDDecks.AortoFemoralWindkesselsImplicitUntilPeriodic")
set(PAMTK_ICRP_UNPACKED "${PAMTK_TEST_OUTPUT_DIR}/icrp110")
set(PAMTK_ICRP_DIR "${PAMTK_ICRP_UNPACKED}/ICRPdata/ICRP110_g4dat")
set(PAMTK_ICRP_DIR "${PAMTK_ICRP_DIR}" PARENT_SCOPE) # for Examples/
if(NOT EXISTS "${PAMTK_ICRP_ARCHIVE}")
  message(WARNING "No ICRP 110 phantoms at ${PAMTK_ICRP_ARCHIVE}: the anatomy tests will fail; "
    "set PAMTK_SHARED_DIR")
endif()
file(MAKE_DIRECTORY "${PAMTK_ICRP_UNPACKED}")
add_test(NAME anatomy.unpack-icrp110
  COMMAND "${CMAKE_COMMAND}" -E tar xzf "${PAMTK_ICRP_ARCHIVE}"
  WORKING_DIRECTORY "${PAMTK_ICRP_UNPACKED}")
set_tests_properties(anatomy.unpack-icrp110 PROPERTIES FIXTURES_SETUP icrp110 LABELS "core;vtk")

add_executable(pamtkAnatomyCoreTests Cxx/TestAnatomyCore.cxx)
target_link_libraries(pamtkAnatomyCoreTests PRIVATE pamtkAnatomyCore GTest::gtest_main)
target_compile_definitions(pamtkAnatomyCoreTests PRIVATE PAMTK_ICRP_DIR="${PAMTK_ICRP_DIR}"
  PAMTK_TEST_OUTPUT_DIR="${PAMTK_TEST_OUTPUT_DIR}" PAMTK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(pamtkAnatomyCoreTests PROPERTIES LABELS core FIXTURES_REQUIRED icrp110)

# The VTK adapters on real data.
add_executable(pamtkFilterTests Cxx/TestCenterlineGraphFilters.cxx Cxx/TestNetworkHemodynamicsFilter.cxx
  Cxx/TestLabelImageTetrahedralMesherFilter.cxx Cxx/TestReferenceBodySource.cxx
  Cxx/TestSurfaceLayerExtrusionFilter.cxx Cxx/TestBioimpedanceSolverFilter.cxx
  Cxx/TestPersonalizationFilters.cxx Cxx/TestVoronoiCenterlinesFilter.cxx
  Cxx/TestVesselSegmentationFilter.cxx Cxx/TestICRPPhantomReader.cxx Cxx/TestCommonConversion.cxx)
target_link_libraries(pamtkFilterTests PRIVATE pamtk::Filters pamtkTestingSupport
  pamtkBioimpedanceCore VTK::IOXML VTK::CommonCore VTK::FiltersCore VTK::FiltersVerdict
  VTK::FiltersGeometry VTK::FiltersGeneral VTK::FiltersSources VTK::ImagingMorphological VTK::IOGeometry
  VTK::IOImage GTest::gtest_main)
# The adapters' conversion layer (Filters/Common, private headers of the module) is tested too.
target_include_directories(pamtkFilterTests PRIVATE "${CMAKE_SOURCE_DIR}/Filters/Common")
target_link_libraries(pamtkFilterTests PRIVATE pamtkCommonCore)
target_compile_definitions(pamtkFilterTests PRIVATE
  PAMTK_TEST_DATA_DIR="${PAMTK_TEST_DATA_DIR}" PAMTK_TEST_OUTPUT_DIR="${PAMTK_TEST_OUTPUT_DIR}"
  PAMTK_SOURCE_DIR="${CMAKE_SOURCE_DIR}" PAMTK_ICRP_DIR="${PAMTK_ICRP_DIR}"
  PAMTK_SVONED_CASES="${PAMTK_SHARED_DIR}/data/hemodynamics/svonedsolver/cases"
  PAMTK_SVONED_REFERENCE="${PAMTK_SHARED_DIR}/data/hemodynamics/svonedsolver/reference")
pamtk_discover_tests(pamtkFilterTests vtk
  "ReferenceBodySource.MeshedAtTwoMillimetresEveryMaterialKeepsItsVolume:LabelImageTetrahedralMesher.LiverBoundaryWithinOneAndAHalfVoxels:SurfaceLayerExtrusion.ElectrodesOnTheReferenceBody:SurfaceLayerExtrusion.SkinOnTheReferenceBody"
  FIXTURES_REQUIRED icrp110)

set(PAMTK_PYTHONPATH "${CMAKE_BINARY_DIR}/${PAMTK_PYTHON_SITE}")
# One ctest per pytest file, so that ctest -j runs them side by side (one pytest of them all
# kept a core busy for 9 minutes while the other idled).
# A ctest per pytest file FOLDER/test_*.py, named PREFIX.<file>, its output in OUTPUT/<file>,
# with the labels LABELS and the environment ENVIRONMENT (every one reads the ICRP phantoms'
# fixture).
function(pamtk_add_pytests folder prefix output labels environment)
  file(GLOB files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.py")
  foreach(file IN LISTS files)
    get_filename_component(name "${file}" NAME_WE)
    add_test(NAME ${prefix}.${name}
      COMMAND "${PAMTK_PYTHON_EXECUTABLE}" -m pytest -q -p no:cacheprovider
        "--basetemp=${output}${name}/tmp" "${file}")
    set_tests_properties(${prefix}.${name} PROPERTIES LABELS "${labels}" FIXTURES_REQUIRED icrp110
      ENVIRONMENT "${environment};PAMTK_TEST_OUTPUT_DIR=${output}${name}")
    file(MAKE_DIRECTORY "${output}${name}")
  endforeach()
endfunction()
if(PAMTK_WRAP_PYTHON)
  pamtk_add_pytests(Python python "${PAMTK_TEST_OUTPUT_DIR}/" python
    "PYTHONPATH=${PAMTK_PYTHONPATH};PAMTK_TEST_DATA_DIR=${PAMTK_TEST_DATA_DIR};PAMTK_ICRP_DIR=${PAMTK_ICRP_DIR};PAMTK_SVONED_CASES=${PAMTK_SHARED_DIR}/data/hemodynamics/svonedsolver/cases")
  # The long ones first on a fresh machine (no ctest cost data yet) [s measured on 2 cores].
  set_tests_properties(python.test_graph PROPERTIES COST 150)
  set_tests_properties(python.test_anatomy PROPERTIES COST 120)
  set_tests_properties(python.test_meshing PROPERTIES COST 110)
  set_tests_properties(python.test_bad_input PROPERTIES COST 75)
  # The frequency groups through the package on two ranks (see FrequencyGroups.TwoRanks).
  add_test(NAME python.mpi_frequency_groups COMMAND "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} 2
    --oversubscribe "${PAMTK_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/mpi_frequency_groups.py")
  set_tests_properties(python.mpi_frequency_groups PROPERTIES LABELS "python;mpi" TIMEOUT 300
    PASS_REGULAR_EXPRESSION "measured: 2 ranks" FAIL_REGULAR_EXPRESSION "Traceback;non-zero exit code"
    ENVIRONMENT "PYTHONPATH=${PAMTK_PYTHONPATH};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  # The distributed solve on a CI-sized body through the package, on two ranks.
  add_test(NAME python.mpi_body COMMAND "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} 2
    --oversubscribe "${PAMTK_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/mpi_body.py")
  set_tests_properties(python.mpi_body PROPERTIES LABELS "python;mpi" TIMEOUT 600
    PASS_REGULAR_EXPRESSION "measured: 2 ranks, body" FAIL_REGULAR_EXPRESSION "Traceback;non-zero exit code"
    ENVIRONMENT "PYTHONPATH=${PAMTK_PYTHONPATH};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# pamtk in VMTK's own pipes: VMTK's Python layer (PypeS and its pure-Python scripts) from the shared
# copy, pamtk found through pamtk-vmtk.pth as an installed pamtk is (Testing/VMTK). Never skipped:
# without the shared copy the tests fail.
set(PAMTK_VMTK_DIR "${PAMTK_SHARED_DIR}/vmtk" CACHE PATH "VMTK's Python layer (site/vmtk, bin/vmtk)")
if(PAMTK_WRAP_PYTHON)
  pamtk_add_pytests(VMTK vmtk "${PAMTK_TEST_OUTPUT_DIR}/vmtk_" "python;vmtk"
    "PYTHONPATH=${PAMTK_PYTHONPATH}:${CMAKE_CURRENT_SOURCE_DIR}/VMTK;PAMTK_ICRP_DIR=${PAMTK_ICRP_DIR};PAMTK_VMTK_DIR=${PAMTK_VMTK_DIR};PAMTK_VMTK_USERBASE=${PAMTK_VMTK_USERBASE};PAMTK_BIN_DIR=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR};PAMTK_TEST_DATA_DIR=${PAMTK_TEST_DATA_DIR};PAMTK_MPIEXEC=${MPIEXEC_EXECUTABLE}")
endif()

# Downstream use: pamtk installed into a prefix, a C++ project built on it by find_package(pamtk)
# and a Python script on the installed package alone (Testing/Consumer).
if(PAMTK_WRAP_PYTHON)
  add_test(NAME install.consumer
    COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${CMAKE_BINARY_DIR}
      -DPREFIX=${PAMTK_TEST_OUTPUT_DIR}/install -DWORK_DIR=${PAMTK_TEST_OUTPUT_DIR}/consumer
      -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Consumer -DPYTHON=${PAMTK_PYTHON_EXECUTABLE}
      -DPYTHON_SITE=${PAMTK_PYTHON_SITE} -DVERSION=${PROJECT_VERSION}
      -DVMTK_DIR=${PAMTK_VMTK_DIR} -DPTH_DIR=${PAMTK_PYTHON_PTH_DIR}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/Consumer/run.cmake")
  set_tests_properties(install.consumer PROPERTIES LABELS install)
endif()

if(PAMTK_BUILD_PARAVIEW_PLUGIN)
  add_test(NAME paraview.pvbatch
    COMMAND "${PAMTK_PVBATCH}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/test_plugin.py"
      "${PAMTK_PARAVIEW_PLUGIN_FILE}" "${PAMTK_TEST_DATA_DIR}" "${PAMTK_ICRP_DIR}"
      "${PAMTK_SHARED_DIR}/data/hemodynamics/svonedsolver/cases")
  set_tests_properties(paraview.pvbatch PROPERTIES LABELS paraview FIXTURES_REQUIRED icrp110
    ENVIRONMENT "PYTHONPATH=${PAMTK_PARAVIEW_PYTHONPATH}")
  # The bioimpedance solver on ParaView's pieces: a one-rank reference, then two ranks.
  set(pamtk_mpi_pvbatch_dir "${PAMTK_TEST_OUTPUT_DIR}/mpi_pvbatch")
  set(pamtk_mpi_pvbatch_script "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/test_mpi_bioimpedance.py")
  add_test(NAME paraview.mpi_bioimpedance COMMAND bash -c
    "mkdir -p '${pamtk_mpi_pvbatch_dir}' && '${PAMTK_PVBATCH}' --force-offscreen-rendering '${pamtk_mpi_pvbatch_script}' '${PAMTK_PARAVIEW_PLUGIN_FILE}' '${pamtk_mpi_pvbatch_dir}' write && '${MPIEXEC_EXECUTABLE}' ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe '${PAMTK_PVBATCH}' --force-offscreen-rendering '${pamtk_mpi_pvbatch_script}' '${PAMTK_PARAVIEW_PLUGIN_FILE}' '${pamtk_mpi_pvbatch_dir}' compare")
  set_tests_properties(paraview.mpi_bioimpedance PROPERTIES LABELS "paraview;mpi" TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PAMTK_PARAVIEW_PYTHONPATH};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    PASS_REGULAR_EXPRESSION "measured: 2 ranks"
    FAIL_REGULAR_EXPRESSION "FAILED;non-zero exit code;rror")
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
