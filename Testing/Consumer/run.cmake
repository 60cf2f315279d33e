# ctest's consumer test: installs pamtk's build (BUILD_DIR) into PREFIX, builds the consumer
# project (SOURCE_DIR) against it with find_package(pamtk) and runs it, then runs the Python
# consumer on the installed package alone (PYTHON, VERSION), then VMTK's registration of the installed
# pype scripts (VMTK_DIR, PTH_DIR). Any failing step fails the test.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code)
  if(NOT code EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${code}): ${command}")
  endif()
endfunction()
file(REMOVE_RECURSE "${PREFIX}" "${WORK_DIR}")
run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}")
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}" -G Ninja "-DCMAKE_PREFIX_PATH=${PREFIX}")
run("${CMAKE_COMMAND}" --build "${WORK_DIR}")
run("${WORK_DIR}/pamtkConsumer")
set(ENV{PYTHONPATH} "${PREFIX}/${PYTHON_SITE}")
run("${PYTHON}" "${SOURCE_DIR}/consumer.py" "${PREFIX}" "${VERSION}")
# VMTK's registration: pamtk-vmtk.pth, the import hook and the commands of the installed package.
set(ENV{PYTHONPATH} "${VMTK_DIR}/site")
run("${PYTHON}" "${SOURCE_DIR}/vmtk_installed.py" "${PREFIX}" "${PTH_DIR}" "${PYTHON_SITE}")
