# Examples are built and run by ctest (label "examples"), so they cannot rot.
add_executable(CenterlineGraphExample Cxx/CenterlineGraph.cxx)
target_link_libraries(CenterlineGraphExample PRIVATE pamtk::Filters VTK::IOXML)
add_executable(CarotidHemodynamicsExample Cxx/CarotidHemodynamics.cxx)
target_link_libraries(CarotidHemodynamicsExample PRIVATE pamtk::Filters VTK::IOXML)

if(BUILD_TESTING)
  set(example_out "${CMAKE_BINARY_DIR}/Testing/Temporary/examples")
  file(MAKE_DIRECTORY "${example_out}")
  set(carotid "${CMAKE_SOURCE_DIR}/Testing/Data/aorta-centerline.vtp")
  add_test(NAME example.cxx.CenterlineGraph
    COMMAND CenterlineGraphExample "${carotid}" "${example_out}/cxx")
  set_tests_properties(example.cxx.CenterlineGraph PROPERTIES LABELS examples
    PASS_REGULAR_EXPRESSION "1D mesh: [0-9]+ nodes")
  add_test(NAME example.cxx.CarotidHemodynamics
    COMMAND CarotidHemodynamicsExample "${carotid}" "${example_out}/carotid_flow.vtp")
  set_tests_properties(example.cxx.CarotidHemodynamics PROPERTIES LABELS examples
    PASS_REGULAR_EXPRESSION "vessel 2: mean flow")
  if(PAMTK_WRAP_PYTHON)
    # A Python example run with the build's pamtk package: name, script, the regular expression
    # its output must show ("" for none), then its arguments.
    function(pamtk_add_python_example name script pass)
      add_test(NAME example.python.${name}
        COMMAND "${PAMTK_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/${script}" ${ARGN})
      set_tests_properties(example.python.${name} PROPERTIES LABELS examples
        ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PAMTK_PYTHON_SITE}")
      if(pass)
        set_tests_properties(example.python.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${pass}")
      endif()
    endfunction()
    pamtk_add_python_example(femoral_occlusion femoral_occlusion.py "" "${example_out}/femoral" 10)
    pamtk_add_python_example(svonedsolver_deck svonedsolver_deck.py "3 segments, 2 outlets; wrote"
      "${PAMTK_SHARED_DIR}/data/hemodynamics/svonedsolver/cases/bifurcation_RCR.in"
      --output "${example_out}/svonedsolver_deck")
    pamtk_add_python_example(label_image_mesh label_image_mesh.py "material 2: [0-9]+ mm"
      "${example_out}/label_image_mesh.vtu")
    pamtk_add_python_example(reference_body reference_body.py "Lung \\(Inflated\\) +[0-9]+ mL"
      "${example_out}/reference_body")
    pamtk_add_python_example(label_image_mesh_liver label_image_mesh.py
      "material 255 \\(Liver\\): [0-9]+ mm"
      "${example_out}/liver_mesh.vtu" "${CMAKE_SOURCE_DIR}/Testing/Data/images/liver.inr.gz"
      "${CMAKE_SOURCE_DIR}/Testing/Data/images/liver_tissues.csv")
    pamtk_add_python_example(skin_and_electrodes skin_and_electrodes.py "inverted tets: 0;"
      "${example_out}/skin_and_electrodes")
    pamtk_add_python_example(bioimpedance_body bioimpedance_body.py " 50 kHz  2-3 +[0-9.]+ +-[0-9.]+"
      "${example_out}/bioimpedance_body")
    pamtk_add_python_example(icrp_phantom icrp_phantom.py "Muscle +[0-9]+ cm"
      "${PAMTK_ICRP_DIR}" --phantom AF --output "${example_out}/icrp_phantom")
    set_tests_properties(example.python.icrp_phantom PROPERTIES FIXTURES_REQUIRED icrp110)
    pamtk_add_python_example(icrp_bioimpedance icrp_bioimpedance.py "in vivo muscle .*: R [0-9.]+ ohm, X -[0-9.]+ ohm.*wrote AF_bioimpedance.vtu"
      "${PAMTK_ICRP_DIR}" --phantom AF --cell-size 16 --facet-size 12 --facet-distance 3
      --output "${example_out}/icrp_bioimpedance")
    # COST: the long ones first on a fresh machine (no ctest cost data yet) [s measured on 2 cores].
    set_tests_properties(example.python.icrp_bioimpedance PROPERTIES FIXTURES_REQUIRED icrp110 COST 85)
    set_tests_properties(example.python.bioimpedance_body PROPERTIES COST 40)
    pamtk_add_python_example(icrp_personalize icrp_personalize.py "Dice with AF, AM personalized: +body 0[.]9.*wrote AM_personalized_to_AF.vti"
      "${PAMTK_ICRP_DIR}" --output "${example_out}/icrp_personalize")
    set_tests_properties(example.python.icrp_personalize PROPERTIES FIXTURES_REQUIRED icrp110)
    pamtk_add_python_example(personalize_body personalize_body.py "folded voxels: 0"
      --output "${example_out}/personalized_body" --spacing 8)
    pamtk_add_python_example(surface_to_graph surface_to_graph.py "edge 2: "
      "${CMAKE_SOURCE_DIR}/Testing/Data/surfaces/aorta-surface-open-ends.stl" --output "${example_out}/surface_to_graph")
    pamtk_add_python_example(image_to_graph image_to_graph.py "edge 2: .*peak velocity"
      --output "${example_out}/image_to_graph")
    pamtk_add_python_example(vascular_graph vascular_graph.py ""
      "${CMAKE_SOURCE_DIR}/Testing/Data/aneurisk_C0015mod_profiles_centerlines.vtp" "${example_out}/python")
    # pamtk in VMTK pipes, as a user with VMTK and pamtk installed runs them: VMTK's launcher and
    # pamtk's commands on PATH, VMTK's package on PYTHONPATH, pamtk found through its .pth file.
    add_test(NAME example.vmtk.carotid_network
      COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/VMTK/carotid_network.sh"
        "${CMAKE_SOURCE_DIR}/Testing/Data/surfaces/aorta-surface-open-ends.stl" "${example_out}/vmtk_carotid")
    set_tests_properties(example.vmtk.carotid_network PROPERTIES LABELS "examples;vmtk"
      PASS_REGULAR_EXPRESSION "Periodic after [0-9]+ cycles.*wrote centerlines.vtp"
      ENVIRONMENT "PATH=${PAMTK_VMTK_DIR}/bin:${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}:$ENV{PATH};PYTHONPATH=${PAMTK_VMTK_DIR}/site;PYTHONUSERBASE=${PAMTK_VMTK_USERBASE}")
  endif()
  if(PAMTK_BUILD_PARAVIEW_PLUGIN)
    # Debian's ParaView renders through GLX: a virtual X server for the screenshot.
    find_program(PAMTK_XVFB_RUN xvfb-run REQUIRED) # used by the wrapper below
    set(xvfb_pvbatch "${CMAKE_SOURCE_DIR}/Testing/xvfb-pvbatch.sh")
    add_test(NAME example.paraview.centerline_graph
      COMMAND "${xvfb_pvbatch}" "${PAMTK_PVBATCH}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/centerline_graph.py"
        "${PAMTK_PARAVIEW_PLUGIN_FILE}" "${carotid}" "${example_out}/paraview")
    set_tests_properties(example.paraview.centerline_graph PROPERTIES LABELS "examples;paraview" RUN_SERIAL ON
      ENVIRONMENT "PYTHONPATH=${PAMTK_PARAVIEW_PYTHONPATH}")
    # The body chain on ICRP AM in ParaView at a CI-sized density (reader -> mesher -> skin and
    # electrodes -> bioimpedance), from the shared copy unpacked by the test fixture.
    add_test(NAME example.paraview.icrp_body_chain
      COMMAND "${xvfb_pvbatch}" "${PAMTK_PVBATCH}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/icrp_body_chain.py"
        "${PAMTK_PARAVIEW_PLUGIN_FILE}" "${PAMTK_ICRP_DIR}/AM/AM_slice1.g4dat" "${example_out}/paraview_icrp")
    set_tests_properties(example.paraview.icrp_body_chain PROPERTIES LABELS "examples;paraview" RUN_SERIAL ON
      FIXTURES_REQUIRED icrp110 ENVIRONMENT "PYTHONPATH=${PAMTK_PARAVIEW_PYTHONPATH}"
      PASS_REGULAR_EXPRESSION "hand-to-foot Z = [0-9.]+ -[0-9.]+j ohm.*wrote icrp_body.vtu and icrp_potential.png")
  endif()
endif()
