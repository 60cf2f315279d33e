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
    add_test(NAME example.python.femoral_occlusion
      COMMAND "${PAMTK_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/femoral_occlusion.py"
        "${example_out}/femoral" 10)
    set_tests_properties(example.python.femoral_occlusion PROPERTIES LABELS examples
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PAMTK_PYTHON_SITE}")
    add_test(NAME example.python.label_image_mesh
      COMMAND "${PAMTK_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/label_image_mesh.py"
        "${example_out}/label_image_mesh.vtu")
    set_tests_properties(example.python.label_image_mesh PROPERTIES LABELS examples
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PAMTK_PYTHON_SITE}"
      PASS_REGULAR_EXPRESSION "material 2: [0-9]+ mm")
    add_test(NAME example.python.reference_body
      COMMAND "${PAMTK_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/reference_body.py"
        "${example_out}/reference_body")
    set_tests_properties(example.python.reference_body PROPERTIES LABELS examples
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PAMTK_PYTHON_SITE}"
      PASS_REGULAR_EXPRESSION "Lung \\(Inflated\\) +[0-9]+ mL")
    add_test(NAME example.python.label_image_mesh_liver
      COMMAND "${PAMTK_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/label_image_mesh.py"
        "${example_out}/liver_mesh.vtu" "${CMAKE_SOURCE_DIR}/Testing/Data/images/liver.inr.gz")
    set_tests_properties(example.python.label_image_mesh_liver PROPERTIES LABELS examples
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PAMTK_PYTHON_SITE}"
      PASS_REGULAR_EXPRESSION "material 255: [0-9]+ mm")
    add_test(NAME example.python.skin_and_electrodes
      COMMAND "${PAMTK_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/skin_and_electrodes.py"
        "${example_out}/skin_and_electrodes")
    set_tests_properties(example.python.skin_and_electrodes PROPERTIES LABELS examples
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PAMTK_PYTHON_SITE}"
      PASS_REGULAR_EXPRESSION "inverted tets: 0;")
    add_test(NAME example.python.vascular_graph
      COMMAND "${PAMTK_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/vascular_graph.py"
        "${CMAKE_SOURCE_DIR}/Testing/Data/aneurisk_C0015mod_profiles_centerlines.vtp" "${example_out}/python")
    set_tests_properties(example.python.vascular_graph PROPERTIES LABELS examples
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PAMTK_PYTHON_SITE}")
  endif()
  if(PAMTK_BUILD_PARAVIEW_PLUGIN)
    # Debian's ParaView renders through GLX: a virtual X server for the screenshot.
    find_program(PAMTK_XVFB_RUN xvfb-run REQUIRED)
    add_test(NAME example.paraview.centerline_graph
      COMMAND "${PAMTK_XVFB_RUN}" -a "${PAMTK_PVBATCH}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/centerline_graph.py"
        "${PAMTK_PARAVIEW_PLUGIN_FILE}" "${carotid}" "${example_out}/paraview")
    set_tests_properties(example.paraview.centerline_graph PROPERTIES LABELS "examples;paraview" RUN_SERIAL ON
      ENVIRONMENT "PYTHONPATH=${PAMTK_PARAVIEW_PYTHONPATH}")
  endif()
endif()
