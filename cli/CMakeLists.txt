# cli: the headless commands. QtCore only; depends on core.
add_library(hybridcal_cli STATIC
  Arguments.cpp Arguments.h
  Commands.cpp Commands.h
  KinematicsCommands.cpp
  CalibrationCommands.cpp
  CompensateCommands.cpp
  DiagnoseCommand.cpp
  StoredCalibrationCommand.cpp
  CompareCommand.cpp
  StorageCommands.cpp
  ProgramCommand.cpp
  AssembleCommands.cpp)
target_link_libraries(hybridcal_cli PUBLIC hybridcal_core)
