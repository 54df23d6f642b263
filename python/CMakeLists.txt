# The `dmo` Python extension module (pybind11). Built into this directory's
# binary folder (build/<preset>/python), which is the import path.
file(GLOB DMO_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no LTO or stripping; the bindings are thin glue around the library
# and an LTO link would only slow the build down.
pybind11_add_module(dmo_python MODULE NO_EXTRAS ${DMO_PYTHON_SOURCES})
set_target_properties(dmo_python PROPERTIES OUTPUT_NAME dmo)
target_link_libraries(dmo_python PRIVATE dmo dmo_warnings)
# Keep the static library's symbols out of the module's dynamic symbol table,
# so they cannot clash with other extension modules loaded into the process.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(dmo_python PRIVATE -Wl,--exclude-libs,ALL)
endif()
