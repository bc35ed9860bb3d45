# app: main(), the headless command line, and the jobs that run solver work off the UI thread.
add_library(hybridcal_cli STATIC
  cli/Arguments.cpp cli/Arguments.h
  cli/Commands.cpp cli/Commands.h
  cli/KinematicsCommands.cpp)
target_link_libraries(hybridcal_cli PUBLIC hybridcal_solver hybridcal_storage Qt6::Core)

add_executable(hybridcal main.cpp Workstation.cpp)
target_link_libraries(hybridcal PRIVATE hybridcal_cli hybridcal_ui)
