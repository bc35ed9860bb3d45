# One Qt Test executable per file: tests/<layer>/tst_<thing>.cpp.
set(HYBRIDCAL_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(hybridcal_add_test source)
  cmake_parse_arguments(ARG "GUI" "" "LIBS" ${ARGN})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    message(FATAL_ERROR "test source ${source} is missing")
  endif()
  get_filename_component(name ${source} NAME_WE)
  get_filename_component(dir ${source} DIRECTORY)
  set(target ${dir}_${name})
  add_executable(${target} ${source})
  hybridcal_qt_target(${target})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} Qt6::Test hybridcal_options)
  target_compile_definitions(${target} PRIVATE HYBRIDCAL_TEST_DATA="${HYBRIDCAL_TEST_DATA}")
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${dir}/${name} COMMAND ${target})
  set_tests_properties(${dir}/${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endfunction()

hybridcal_add_test(model/tst_forwardkinematics.cpp LIBS hybridcal_model hybridcal_storage)
hybridcal_add_test(model/tst_inversekinematics.cpp LIBS hybridcal_solver)
hybridcal_add_test(model/tst_parallelkinematics.cpp LIBS hybridcal_solver)
hybridcal_add_test(model/tst_jacobians.cpp LIBS hybridcal_solver)
hybridcal_add_test(solver/tst_circularanalysis.cpp LIBS hybridcal_solver)
hybridcal_add_test(solver/tst_identification.cpp LIBS hybridcal_solver hybridcal_storage)
hybridcal_add_test(storage/tst_parameterfile.cpp LIBS hybridcal_storage)
hybridcal_add_test(cli/tst_commandline.cpp LIBS hybridcal_storage)
add_dependencies(cli_tst_commandline hybridcal)
hybridcal_add_test(cli/tst_commandtables.cpp LIBS hybridcal_app)
add_dependencies(cli_tst_commandtables hybridcal) # runs build/bin/hybridcal against the tables it links

# storage: every repository test runs on SQLite, and on PostgreSQL when HYBRIDCAL_TEST_PG is set.
hybridcal_add_test(storage/tst_repositories.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_migrations.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_importers.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_reliability.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_fuzz.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_cli.cpp LIBS hybridcal_storage)
add_dependencies(storage_tst_cli hybridcal) # runs build/bin/hybridcal

hybridcal_add_test(ui/tst_polarplot.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_reportviewer.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_mainwindow.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_wizard.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_responsiveness.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_snapshot.cpp LIBS hybridcal_app)

add_subdirectory(bench)
