find_package(GTest REQUIRED)
file(GLOB DMO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.cpp)
add_executable(dmo_tests ${DMO_TEST_SOURCES})
target_link_libraries(dmo_tests PRIVATE dmo GTest::gtest_main dmo_warnings)
target_include_directories(dmo_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dmo_tests PRIVATE
  DMO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DMO_REPO_DATA="${PROJECT_SOURCE_DIR}/data"
  DMO_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes")
include(GoogleTest)
gtest_discover_tests(dmo_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# CLI end-to-end tests (exit codes, atomic output, reports).
if(DMO_BUILD_APPS)
  # With the Python module, the CLI is also checked against the option table (dmo.OPTIONS).
  set(DMO_CLI_TEST_PYTHON "")
  if(TARGET dmo_python)
    set(DMO_CLI_TEST_PYTHON $<TARGET_FILE_DIR:dmo_python>/..)
  endif()
  add_test(NAME cli_end_to_end
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:dmo_cli> ${PROJECT_SOURCE_DIR} ${DMO_CLI_TEST_PYTHON})
  set_tests_properties(cli_end_to_end PROPERTIES TIMEOUT 300)
  # The man page and the bash completion against the CLI's own --help.
  add_test(NAME cli_docs_completion
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/docs_test.sh $<TARGET_FILE:dmo_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli_docs_completion PROPERTIES TIMEOUT 60)
  find_program(DMO_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(DMO_PYTHON3)
    add_test(NAME io_meshio_cross_check
             COMMAND ${DMO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/io/meshio_cross_check.py $<TARGET_FILE:dmo_cli>)
    set_tests_properties(io_meshio_cross_check PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
    add_test(NAME io_data_arrays_cli
             COMMAND ${DMO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/io/data_arrays_cli_check.py $<TARGET_FILE:dmo_cli>)
    set_tests_properties(io_data_arrays_cli PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
    # --plot: SVG and HTML reports (rendered in headless Chromium where it is installed; 77 = skipped).
    add_test(NAME cli_plots
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot_test.sh $<TARGET_FILE:dmo_cli> ${PROJECT_SOURCE_DIR} ${DMO_PYTHON3})
    set_tests_properties(cli_plots PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)
  endif()
endif()

# Python bindings (python/): run with the interpreter the module was built for.
if(TARGET dmo_python)
  add_test(NAME python_bindings
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=$<TARGET_FILE_DIR:dmo_python>/..
                   ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_bindings.py)
  set_tests_properties(python_bindings PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

# The source layers include only downwards (scripts/check-layers.sh).
add_test(NAME source_layers COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-layers.sh)
