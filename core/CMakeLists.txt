# core: QtCore. The application's use cases between model/solver/storage below and cli/ui
# above: the jobs that run solver and storage work off the UI thread, storing a calibration,
# presets, report data.
add_library(hybridcal_core STATIC
  Job.cpp Job.h
  ReportJson.cpp ReportJson.h
  CalibrationJob.cpp CalibrationJob.h
  MonteCarloJob.cpp MonteCarloJob.h
  VerificationJob.cpp VerificationJob.h
  PlanJob.cpp PlanJob.h
  LoadTestsJob.cpp LoadTestsJob.h
  ComparisonJob.cpp ComparisonJob.h
  HistoryJob.cpp HistoryJob.h
  AcquireJob.cpp AcquireJob.h
  StoreCalibrationJob.cpp StoreCalibrationJob.h
  LinkAfterTestJob.cpp LinkAfterTestJob.h
  Tr.h
  ImportJob.cpp ImportJob.h
  CompensateJob.cpp CompensateJob.h
  TraceImport.cpp TraceImport.h
  RecordingAssembly.cpp RecordingAssembly.h
  MachineRun.cpp MachineRun.h
  CommandDatabase.cpp CommandDatabase.h
  CalibrationStore.cpp CalibrationStore.h
  TruthPresets.cpp TruthPresets.h
  CalibrationReportData.cpp CalibrationReportData.h)
target_link_libraries(hybridcal_core PUBLIC hybridcal_solver hybridcal_storage Qt6::Core Qt6::Concurrent)
hybridcal_qt_target(hybridcal_core)
