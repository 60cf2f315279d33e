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

set(pamtk_python_files __init__.py __main__.py cli.py decks.py graphs.py render.py femoral.py meshing.py
  bioimpedance.py personalization.py anatomy.py io.py pipeline.py data/carotid_centerlines.vtp data/example_control_planes.csv
  data/carotid.mha data/README.md)
# pamtk in VMTK pipes (pamtk.vmtkscripts): the pype scripts, their machinery, the import hook.
set(pamtk_vmtk_scripts pamtkvoronoicenterlines pamtkvesselsegmentation pamtkcenterlinegraph
  pamtkcenterlinegraphmesher pamtknetworkhemodynamics pamtkreferencebody pamtklabelimagemesher
  pamtksurfacelayer pamtkbioimpedance pamtkanthropometricscaling pamtkpiecewiseaffinewarp
  pamtkassigntissuenames pamtktetrahedralmeshquality pamtkicrpphantomreader pamtkcgalimagereader
  pamtkimagereader pamtkimagewriter pamtkmeshreader pamtkmeshwriter pamtktablereader
  pamtktablewriter pamtkcontrolpointsreader)
list(APPEND pamtk_python_files vmtkscripts/__init__.py vmtkscripts/__main__.py
  vmtkscripts/_script.py vmtkscripts/_io.py)
foreach(name IN LISTS pamtk_vmtk_scripts)
  list(APPEND pamtk_python_files vmtkscripts/${name}.py)
endforeach()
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
# The import hook is a top-level module (beside the package), so that the .pth file loads it
# at every Python start without importing pamtk (and VTK).
set(pamtk_hook_out "${CMAKE_BINARY_DIR}/${PAMTK_PYTHON_SITE}/pamtk_vmtk_hook.py")
add_custom_command(OUTPUT "${pamtk_hook_out}"
  COMMAND ${CMAKE_COMMAND} -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/pamtk_vmtk_hook.py" "${pamtk_hook_out}"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/pamtk_vmtk_hook.py")
list(APPEND pamtk_python_outputs "${pamtk_hook_out}")
install(FILES pamtk_vmtk_hook.py DESTINATION "${PAMTK_PYTHON_SITE}")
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

# VMTK's registration. `pamtk-vmtk.pth` in a site directory Python reads at start-up (default:
# <prefix>/lib/python3.X/dist-packages, Debian's for /usr/local) adds pamtk's package folder to
# sys.path and installs the hook that makes the scripts importable as vmtk.<name>. It is written
# at install time, so that `cmake --install --prefix P` points it at P.
execute_process(COMMAND "${PAMTK_PYTHON_EXECUTABLE}" -c
  "import sys; print('lib/python%d.%d/dist-packages' % sys.version_info[:2])"
  OUTPUT_VARIABLE pamtk_pth_default OUTPUT_STRIP_TRAILING_WHITESPACE)
set(PAMTK_PYTHON_PTH_DIR "${pamtk_pth_default}" CACHE STRING
  "Site directory (relative to the prefix) for pamtk-vmtk.pth, VMTK's registration of pamtk's pype scripts")
set(PAMTK_PTH_LINE "import pamtk_vmtk_hook; pamtk_vmtk_hook.install()")
install(CODE "
  set(site \"\${CMAKE_INSTALL_PREFIX}/${PAMTK_PYTHON_SITE}\")
  set(pth \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${PAMTK_PYTHON_PTH_DIR}/pamtk-vmtk.pth\")
  message(STATUS \"Installing: \${pth}\")
  file(WRITE \"\${pth}\" \"\${site}\\n${PAMTK_PTH_LINE}\\n\")")
# The same in the build tree, for the tests: a user site directory (PYTHONUSERBASE=<build>/vmtk-userbase)
# that Python reads at start-up as it reads an installed site directory.
string(REGEX REPLACE "^lib/(python[0-9.]+)/.*" "\\1" pamtk_python_version_dir "${PAMTK_PYTHON_PTH_DIR}")
set(PAMTK_VMTK_USERBASE "${CMAKE_BINARY_DIR}/vmtk-userbase" CACHE INTERNAL "")
file(WRITE "${PAMTK_VMTK_USERBASE}/lib/${pamtk_python_version_dir}/site-packages/pamtk-vmtk.pth"
  "${CMAKE_BINARY_DIR}/${PAMTK_PYTHON_SITE}\n${PAMTK_PTH_LINE}\n")

# A command per pype script, as VMTK's vmtk<name> commands: the build tree's (on the build's
# package) and the installed ones (on the installed package, found from the command's place).
foreach(name IN LISTS pamtk_vmtk_scripts)
  file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/${name}" CONTENT
"#!/bin/sh
PYTHONPATH=\"${CMAKE_BINARY_DIR}/${PAMTK_PYTHON_SITE}\${PYTHONPATH:+:\$PYTHONPATH}\" exec \"${PAMTK_PYTHON_EXECUTABLE}\" -m pamtk.vmtkscripts ${name} \"$@\"
" FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/installed-commands/${name}" CONTENT
"#!/bin/sh
here=$(dirname \"$(readlink -f \"$0\")\")
PYTHONPATH=\"$here/../${PAMTK_PYTHON_SITE}\${PYTHONPATH:+:\$PYTHONPATH}\" exec \"${PAMTK_PYTHON_EXECUTABLE}\" -m pamtk.vmtkscripts ${name} \"$@\"
")
  install(PROGRAMS "${CMAKE_CURRENT_BINARY_DIR}/installed-commands/${name}" DESTINATION "${CMAKE_INSTALL_BINDIR}")
endforeach()
