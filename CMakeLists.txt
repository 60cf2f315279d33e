cmake_minimum_required(VERSION 3.16)
project(pamtk VERSION 0.1.0 LANGUAGES C CXX)

# Build pitfalls measured on Debian 12 (ARCHITECTURE.md): GNUInstallDirs before the module system,
# shared libraries, CTest at top level.
include(GNUInstallDirs)
include(CTest)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The ParaView pamtk's plugin is built for (Debian 12's), named once.
set(PAMTK_PARAVIEW_VERSION 5.11)

# Second pass: the ParaView plugin, compiled against ParaView's own VTK (Wrapping/ParaView).
if(PAMTK_PARAVIEW_PLUGIN_PASS)
  # No errno from the math functions: sqrt, exp, log inline to instructions in the hot loops.
add_compile_options(-Wall -Wextra -fno-math-errno)
  find_package(ParaView ${PAMTK_PARAVIEW_VERSION} REQUIRED COMPONENTS RemotingCore RemotingServerManager VTKExtensionsCore)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Wrapping/ParaView/paraview.plugin"
    PROVIDES_PLUGINS pamtk_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS ${pamtk_plugins}
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-${PAMTK_PARAVIEW_VERSION}/plugins")
  return()
endif()

option(PAMTK_WRAP_PYTHON "Build the pamtk Python package" ON)
option(PAMTK_BUILD_PARAVIEW_PLUGIN "Build the ParaView plugin (a second compile against ParaView's VTK)" ON)
option(PAMTK_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)
option(PAMTK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(PAMTK_PARAVIEW_PREFIX "${CMAKE_CURRENT_SOURCE_DIR}/.deps/paraview-prefix" CACHE PATH
  "Prefix with a complete ParaView ${PAMTK_PARAVIEW_VERSION} development install (scripts/paraview-prefix.sh makes it)")

# No errno from the math functions: sqrt, exp, log inline to instructions in the hot loops.
add_compile_options(-Wall -Wextra -fno-math-errno)
if(PAMTK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Debian python3, the one with VTK 9.1")
set(pamtk_vtk_python_components)
if(PAMTK_WRAP_PYTHON)
  find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
  set(pamtk_vtk_python_components Python WrappingPythonCore)
endif()
find_package(VTK 9.1 REQUIRED COMPONENTS ${pamtk_vtk_python_components}
  CommonCore CommonDataModel CommonExecutionModel CommonMisc ParallelCore
  IOXML IOLegacy IOGeometry FiltersCore FiltersSources FiltersVerdict FiltersGeometry
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle IOImage)

# Installed binaries find pamtk's library relative to themselves: bin/ and the Python package.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}" "$ORIGIN/../../..")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES pamtk::Filters
  PROVIDES_MODULES pamtk_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${pamtk_modules}
  INSTALL_EXPORT pamtk
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/pamtk"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/pamtk"
  VERSION "${PROJECT_VERSION}")

if(PAMTK_WRAP_PYTHON)
  add_subdirectory(Wrapping/Python)
endif()

# find_package(pamtk): the package and version files beside the module's targets.
include(CMakePackageConfigHelpers)
set(PAMTK_PYTHON_SITE_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
configure_package_config_file(CMake/pamtk-config.cmake.in
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/pamtk/pamtk-config.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/pamtk"
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR PAMTK_PYTHON_SITE_ABSOLUTE)
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/pamtk/pamtk-config-version.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/pamtk/pamtk-config.cmake"
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/pamtk/pamtk-config-version.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/pamtk")
if(PAMTK_BUILD_PARAVIEW_PLUGIN)
  add_subdirectory(Wrapping/ParaView)
endif()
if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
add_subdirectory(Examples)
if(PAMTK_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif()
