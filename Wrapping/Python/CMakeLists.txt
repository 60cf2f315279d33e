# The pamtk Python package: the wrapped module (pamtk.pamtkFilters) plus the pure-Python parts
# (command line, rendering), laid out in the build tree exactly as installed, so that
# PYTHONPATH=<build>/lib/python3/dist-packages works without installing.
set(PAMTK_PYTHON_SITE "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
  "Python package destination, relative to the prefix")
vtk_module_wrap_python(
  MODULES ${pamtk_modules}
  TARGET pamtk::Python
  PYTHON_PACKAGE pamtk
  MODULE_DESTINATION "${PAMTK_PYTHON_SITE}"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/pamtk"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_HEADERS OFF
  BUILD_STATIC OFF)

set(pamtk_python_files __init__.py __main__.py cli.py graphs.py render.py femoral.py meshing.py
  bioimpedance.py personalization.py anatomy.py io.py pipeline.py data/carotid_centerlines.vtp data/example_control_planes.csv
  data/carotid.mha data/README.md)
set(pamtk_python_outputs)
foreach(f IN LISTS pamtk_python_files)
  set(out "${CMAKE_BINARY_DIR}/${PAMTK_PYTHON_SITE}/pamtk/${f}")
  add_custom_command(OUTPUT "${out}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/pamtk/${f}" "${out}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/pamtk/${f}")
  list(APPEND pamtk_python_outputs "${out}")
  get_filename_component(subdir "${f}" DIRECTORY)
  install(FILES "pamtk/${f}" DESTINATION "${PAMTK_PYTHON_SITE}/pamtk/${subdir}")
endforeach()
# __version__ from the project's version.
set(pamtk_version_py "${CMAKE_BINARY_DIR}/${PAMTK_PYTHON_SITE}/pamtk/_version.py")
file(CONFIGURE OUTPUT "${pamtk_version_py}" CONTENT
  "__version__ = \"${PROJECT_VERSION}\"  # written by CMake from project(pamtk VERSION ...)\n")
install(FILES "${pamtk_version_py}" DESTINATION "${PAMTK_PYTHON_SITE}/pamtk")
add_custom_target(pamtk_python_package ALL DEPENDS ${pamtk_python_outputs})

# The `pamtk` command: Debian's python3 (the one with VTK) on the package.
set(PAMTK_PYTHON_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH "Python with VTK 9.1 (Debian's)")
file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/pamtk" CONTENT
"#!/bin/sh
PYTHONPATH=\"${CMAKE_BINARY_DIR}/${PAMTK_PYTHON_SITE}\${PYTHONPATH:+:\$PYTHONPATH}\" exec \"${PAMTK_PYTHON_EXECUTABLE}\" -m pamtk \"$@\"
" FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/pamtk-installed" CONTENT
"#!/bin/sh
here=$(dirname \"$(readlink -f \"$0\")\")
PYTHONPATH=\"$here/../${PAMTK_PYTHON_SITE}\${PYTHONPATH:+:\$PYTHONPATH}\" exec \"${PAMTK_PYTHON_EXECUTABLE}\" -m pamtk \"$@\"
")
install(PROGRAMS "${CMAKE_CURRENT_BINARY_DIR}/pamtk-installed" DESTINATION "${CMAKE_INSTALL_BINDIR}" RENAME pamtk)
