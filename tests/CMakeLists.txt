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
  target_compile_definitions(${target} PRIVATE HYBRIDCAL_TEST_DATA="${HYBRIDCAL_TEST_DATA}" HYBRIDCAL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${dir}/${name} COMMAND ${target})
  set_tests_properties(${dir}/${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endfunction()

hybridcal_add_test(model/tst_forwardkinematics.cpp LIBS hybridcal_model hybridcal_storage)
hybridcal_add_test(model/tst_inversekinematics.cpp LIBS hybridcal_solver)
hybridcal_add_test(model/tst_parallelkinematics.cpp LIBS hybridcal_solver)
hybridcal_add_test(model/tst_jacobians.cpp LIBS hybridcal_solver)
hybridcal_add_test(solver/tst_circularanalysis.cpp LIBS hybridcal_solver)
hybridcal_add_test(solver/tst_diagnostics.cpp LIBS hybridcal_solver)
hybridcal_add_test(solver/tst_tolerances.cpp LIBS hybridcal_solver)
hybridcal_add_test(solver/tst_identification.cpp LIBS hybridcal_solver hybridcal_storage)
hybridcal_add_test(solver/tst_toolpath.cpp LIBS hybridcal_solver)
hybridcal_add_test(solver/tst_prediction.cpp LIBS hybridcal_solver)
hybridcal_add_test(solver/tst_calibrationcomparison.cpp LIBS hybridcal_solver)
hybridcal_add_test(solver/tst_taskplan.cpp LIBS hybridcal_solver hybridcal_storage)
hybridcal_add_test(solver/tst_barplan.cpp LIBS hybridcal_solver)
hybridcal_add_test(solver/tst_measurementprogram.cpp LIBS hybridcal_solver hybridcal_storage)
hybridcal_add_test(solver/tst_assembly.cpp LIBS hybridcal_core)
add_dependencies(solver_tst_assembly hybridcal) # runs build/bin/hybridcal simulate-recordings and assemble
hybridcal_add_test(storage/tst_parameterfile.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_profilefile.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_strictjson.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_axisprogramfile.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_toolpathfile.cpp LIBS hybridcal_storage)
hybridcal_add_test(core/tst_job.cpp LIBS hybridcal_core)
hybridcal_add_test(core/tst_jobs.cpp LIBS hybridcal_core)
hybridcal_add_test(core/tst_truthpresets.cpp LIBS hybridcal_core)
hybridcal_add_test(core/tst_calibrationstore.cpp LIBS hybridcal_core)
hybridcal_add_test(core/tst_history.cpp LIBS hybridcal_core)
hybridcal_add_test(core/tst_compensatejob.cpp LIBS hybridcal_core)
hybridcal_add_test(cli/tst_commandline.cpp LIBS hybridcal_storage)
add_dependencies(cli_tst_commandline hybridcal)
hybridcal_add_test(cli/tst_commandtables.cpp LIBS hybridcal_app)
add_dependencies(cli_tst_commandtables hybridcal) # runs build/bin/hybridcal against the tables it links
hybridcal_add_test(cli/tst_outputs.cpp)
add_dependencies(cli_tst_outputs hybridcal) # runs build/bin/hybridcal onto a full disk, FIFOs and folders
hybridcal_add_test(cli/tst_compensate.cpp LIBS hybridcal_solver hybridcal_storage)
add_dependencies(cli_tst_compensate hybridcal)
hybridcal_add_test(cli/tst_diagnose.cpp LIBS hybridcal_storage)
add_dependencies(cli_tst_diagnose hybridcal) # runs circle and diagnose as a user does
hybridcal_add_test(cli/tst_program.cpp LIBS hybridcal_solver hybridcal_storage)
add_dependencies(cli_tst_program hybridcal) # runs build/bin/hybridcal program
hybridcal_add_test(cli/tst_compare.cpp LIBS hybridcal_storage)
add_dependencies(cli_tst_compare hybridcal) # runs import, calibrate and compare as a user does
hybridcal_add_test(cli/tst_campaignchain.cpp)
add_dependencies(cli_tst_campaignchain hybridcal) # plan → program → recordings → assemble → calibrate → circle
hybridcal_add_test(cli/tst_barschain.cpp LIBS hybridcal_solver hybridcal_storage)
add_dependencies(cli_tst_barschain hybridcal) # program --bars → one ball-bar log per bar → assemble → calibrate
hybridcal_add_test(cli/tst_report.cpp LIBS hybridcal_model)
add_dependencies(cli_tst_report hybridcal) # simulate → import → calibrate --session → circle → import-trace → report

# storage: every repository test runs on SQLite, and on PostgreSQL when HYBRIDCAL_TEST_PG is set.
hybridcal_add_test(storage/tst_repositories.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_migrations.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_importers.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_foreigntrace.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_reliability.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_stagedfiles.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_fuzz.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_fuzzdatabase.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_databasesafety.cpp LIBS hybridcal_storage)
hybridcal_add_test(storage/tst_cli.cpp LIBS hybridcal_storage)
add_dependencies(storage_tst_cli hybridcal) # runs build/bin/hybridcal

hybridcal_add_test(ui/tst_polarplot.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_reportviewer.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_calibrationreport.cpp LIBS hybridcal_ui)
add_dependencies(ui_tst_calibrationreport hybridcal) # makes its database with build/bin/hybridcal
hybridcal_add_test(ui/tst_diagnosticsmodel.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_verdicts.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_foreigntracedialog.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_mainwindow.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_wizard.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_measureonmachine.cpp LIBS hybridcal_ui)
add_dependencies(ui_tst_measureonmachine hybridcal) # runs build/bin/hybridcal program, simulate-recordings and assemble
hybridcal_add_test(ui/tst_responsiveness.cpp LIBS hybridcal_ui)
# Measures the event loop's latency: alone, so that other tests do not load the two cores.
set_tests_properties(ui/tst_responsiveness PROPERTIES RUN_SERIAL TRUE)
hybridcal_add_test(ui/tst_snapshot.cpp LIBS hybridcal_app)
hybridcal_add_test(ui/tst_language.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_numberlist.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_compensatedialog.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_history.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_campaign.cpp LIBS hybridcal_ui)
hybridcal_add_test(ui/tst_campaignrun.cpp LIBS hybridcal_ui)

add_subdirectory(bench)
