# ui: QtWidgets + QCustomPlot. Views, models, wizard, report viewer. Depends on all layers below.
add_library(hybridcal_ui STATIC
  PolarDeviationPlot.cpp PolarDeviationPlot.h
  CircularFiguresModel.cpp CircularFiguresModel.h
  DiagnosticsModel.cpp DiagnosticsModel.h
  VerdictModel.cpp VerdictModel.h
  CircularReportPdf.cpp CircularReportPdf.h
  report/ReportLayout.cpp report/ReportLayout.h
  report/ReportPlots.cpp report/ReportPlots.h
  report/CalibrationReport.cpp report/CalibrationReport.h
  CircularReportViewer.cpp CircularReportViewer.h
  ForeignTraceDialog.cpp ForeignTraceDialog.h
  ImportDialog.cpp ImportDialog.h
  wizard/CalibrationWizard.cpp wizard/CalibrationWizard.h
  wizard/CalibrationState.cpp wizard/CalibrationState.h
  wizard/WizardSupport.cpp wizard/WizardSupport.h
  wizard/SetupPage.cpp wizard/SetupPage.h
  wizard/PlanPage.cpp wizard/PlanPage.h
  wizard/AcquirePage.cpp wizard/AcquirePage.h
  acquire/MachineRunSetup.h
  acquire/RecordingPlot.cpp acquire/RecordingPlot.h
  acquire/RecordingsPanel.cpp acquire/RecordingsPanel.h
  acquire/ManualLengthsPanel.cpp acquire/ManualLengthsPanel.h
  wizard/IdentifyPage.cpp wizard/IdentifyPage.h
  wizard/ReviewPage.cpp wizard/ReviewPage.h
  wizard/VerifyPage.cpp wizard/VerifyPage.h
  wizard/SavePage.cpp wizard/SavePage.h
  MainWindow.cpp MainWindow.h
  ProfileEditor.cpp ProfileEditor.h
  RecordBrowser.cpp RecordBrowser.h RecordTableModel.h
  RecordFilter.cpp RecordFilter.h
  records/ProfilesPage.cpp records/ProfilesPage.h
  records/SessionsPage.cpp records/SessionsPage.h
  records/CalibrationsPage.cpp records/CalibrationsPage.h
  records/CircularTestsPage.cpp records/CircularTestsPage.h
  records/RecordFormat.h
  history/HistoryPage.cpp history/HistoryPage.h
  history/ComparisonDialog.cpp history/ComparisonDialog.h
  Icons.cpp Icons.h
  Language.cpp Language.h
  ParameterText.cpp ParameterText.h
  SolverText.cpp SolverText.h
  NumberList.cpp NumberList.h
  HelpBrowser.cpp HelpBrowser.h
  compensation/CompensateDialog.cpp compensation/CompensateDialog.h
  compensation/CompensationPreview.cpp compensation/CompensationPreview.h
  ${CMAKE_SOURCE_DIR}/resources/ui.qrc)
target_link_libraries(hybridcal_ui PUBLIC hybridcal_core Qt6::Widgets Qt6::PrintSupport
  PRIVATE QCustomPlotQt6::QCustomPlotQt6)
hybridcal_qt_target(hybridcal_ui)
