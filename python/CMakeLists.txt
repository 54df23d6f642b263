# The `dmo` Python package: the pybind11 extension module dmo._dmo and the
# Python modules of python/dmo around it (signatures, meshio, stubs). Both go
# to this directory's binary folder, build/<preset>/python/dmo; its parent,
# build/<preset>/python, is the import path.
file(GLOB DMO_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no LTO or stripping; the bindings are thin glue around the library
# and an LTO link would only slow the build down.
pybind11_add_module(dmo_python MODULE NO_EXTRAS ${DMO_PYTHON_SOURCES})
set_target_properties(dmo_python PROPERTIES OUTPUT_NAME _dmo LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/dmo)
target_link_libraries(dmo_python PRIVATE dmo dmo_warnings)
# Keep the static library's symbols out of the module's dynamic symbol table,
# so they cannot clash with other extension modules loaded into the process.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(dmo_python PRIVATE -Wl,--exclude-libs,ALL)
endif()
# The package's Python files, copied beside the module (CMake re-runs when one changes).
file(GLOB DMO_PYTHON_PACKAGE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dmo/*)
foreach(file ${DMO_PYTHON_PACKAGE})
  get_filename_component(name ${file} NAME)
  if(NOT name STREQUAL "__pycache__")
    configure_file(${file} ${CMAKE_CURRENT_BINARY_DIR}/dmo/${name} COPYONLY)
  endif()
endforeach()
