# app: main(), the workstation and the snapshot renderer: the only place that links ui and cli
# together.
add_library(hybridcal_app STATIC
  Workstation.cpp
  Snapshot.cpp Snapshot.h
  MeasureSnapshot.cpp MeasureSnapshot.h
  SnapshotCommand.cpp
  ReportCommand.cpp ReportCommand.h)
target_link_libraries(hybridcal_app PUBLIC hybridcal_cli hybridcal_ui)
hybridcal_qt_target(hybridcal_app)

add_executable(hybridcal main.cpp)
target_link_libraries(hybridcal PRIVATE hybridcal_app)
