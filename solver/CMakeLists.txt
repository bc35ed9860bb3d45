# solver: C++ + Ceres + Eigen. Virtual prototype, planning, identification, identifiability,
# compensation, circular tests and their ISO 230-4 analysis. No Qt. Depends on model only.
add_library(hybridcal_solver STATIC
  SolverError.h NumericalRank.h
  CeresLogging.cpp CeresLogging.h
  Prototype.cpp Prototype.h
  Planning.cpp Planning.h
  Identification.cpp Identification.h
  FitPlausibility.cpp FitPlausibility.h
  Findings.cpp
  CircularAnalysis.cpp CircularAnalysis.h
  CircularTest.cpp CircularTest.h
  Diagnostics.cpp Diagnostics.h
  Tolerances.cpp Tolerances.h
  MonteCarlo.cpp MonteCarlo.h
  MeasurementProgram.cpp MeasurementProgram.h
  Prediction.cpp Prediction.h
  CalibrationComparison.cpp CalibrationComparison.h
  ToolPathCompensation.cpp ToolPathCompensation.h
  ToolPathRun.cpp ToolPathRun.h
  SteadyRunDetector.cpp SteadyRunDetector.h
  Assembly.cpp Assembly.h
  RecordingSimulation.cpp RecordingSimulation.h)
target_link_libraries(hybridcal_solver PUBLIC hybridcal_model PRIVATE Ceres::ceres fmt::fmt)
