# app: main(), the headless command line, and the jobs that run solver work off the UI thread.

# Job objects and result JSON, shared by the command line and the UI.
add_library(hybridcal_jobs STATIC
  jobs/ReportJson.cpp jobs/ReportJson.h
  jobs/CalibrationJob.cpp jobs/CalibrationJob.h
  jobs/MonteCarloJob.cpp jobs/MonteCarloJob.h
  jobs/ImportJob.cpp jobs/ImportJob.h
  jobs/TraceImport.cpp jobs/TraceImport.h)
target_link_libraries(hybridcal_jobs PUBLIC hybridcal_solver hybridcal_storage Qt6::Core Qt6::Concurrent)

add_library(hybridcal_cli STATIC
  cli/Arguments.cpp cli/Arguments.h
  cli/Commands.cpp cli/Commands.h
  cli/KinematicsCommands.cpp
  cli/CalibrationCommands.cpp
  cli/StoredCalibrationCommand.cpp
  cli/StorageCommands.cpp)
target_link_libraries(hybridcal_cli PUBLIC hybridcal_jobs)

add_executable(hybridcal main.cpp Workstation.cpp cli/SnapshotCommand.cpp)
target_link_libraries(hybridcal PRIVATE hybridcal_cli hybridcal_ui)
