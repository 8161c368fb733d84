cmake_minimum_required(VERSION 3.16)
project(MitralKit VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Shared: the plugin (MitralKit.so) and the filter module next to it
# (lib/paraview-X.Y/plugins/MitralKit/libMitralKitFilters.so), which both the plugin and the
# Python package `mitralkit` link, so one copy of the filter classes is loaded. Only the
# VTK-free core (Filters/Core) is a static library, linked into the filter module.
set(BUILD_SHARED_LIBS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings on for everything compiled here: the core, the filter module and its wrappers, the
# plugin, the tests and the benchmark (the core adds -Wpedantic -Wshadow). VTK and ParaView
# headers come from imported targets, hence as system headers, and stay quiet.
add_compile_options($<$<CXX_COMPILER_ID:GNU,Clang>:-Wall$<SEMICOLON>-Wextra>)

# Memory and undefined-behaviour checks of everything built here (scripts/sanitize.sh).
option(MITRALKIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(MITRALKIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Debian's ParaView only resolves when the components in use are named.
find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

include(GNUInstallDirs)
# Where the plugin goes, below the library folder: named after the ParaView it is built for.
set(MITRALKIT_PLUGIN_SUBDIR
  "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# Geometry and deck algorithms with no VTK types: testable on their own.
add_subdirectory(Filters/Core)

# What Plugin/CMakeLists.txt builds the plugin from: the filter module's description and the
# folder of the server-manager XML (one file per filter).
set(MITRALKIT_MODULE_FILE "${PROJECT_SOURCE_DIR}/Filters/vtk.module")
set(MITRALKIT_XML_DIR "${PROJECT_SOURCE_DIR}/XML")

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

paraview_plugin_build(
  PLUGINS ${plugins}
  AUTOLOAD ${plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${MITRALKIT_PLUGIN_SUBDIR}"
  DISABLE_XML_DOCUMENTATION ON)

# The filter classes for plain Python too (`from mitralkit import MitralKitFilters`), so that
# scripts can run MitralKit pipelines without ParaView proxies, e.g. one case per MPI rank.
vtk_module_wrap_python(
  MODULES MitralKit::Filters
  TARGET MitralKit::PythonWrapping
  WRAPPED_MODULES mitralkit_wrapped_modules
  PYTHON_PACKAGE "mitralkit"
  MODULE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python"
  # Where the module's library is installed (the plugin's folder), for the install RPATH.
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/${MITRALKIT_PLUGIN_SUBDIR}/MitralKit"
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF)
# The package's __init__.py, in the build tree (tests run from there) and installed beside the
# wrapped module.
set(mitralkit_init "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/python/mitralkit/__init__.py")
file(WRITE "${mitralkit_init}"
  "\"\"\"MitralKit's VTK filters as Python classes (vtkPointCloudToLeaflet, ...).\"\"\"\n")
install(FILES "${mitralkit_init}"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/python/mitralkit"
  COMPONENT python)
set(MITRALKIT_PYTHON_DIR "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/python")

set(MITRALKIT_PLUGIN_DIR
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${MITRALKIT_PLUGIN_SUBDIR}/MitralKit")

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
