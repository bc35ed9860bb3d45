# model: pure C++ and Eigen — geometry, error parameters, kinematics, Jacobians. No Qt.
add_library(hybridcal_model STATIC
  ErrorParameters.cpp ErrorParameters.h
  Geometry.h Units.h SerialChain.h Measurement.h CircularTrace.h ToolPath.h
  Kinematics.cpp Kinematics.h
  AxisProgram.cpp AxisProgram.h Recording.h
  Tolerances.cpp Tolerances.h)
target_link_libraries(hybridcal_model PUBLIC Eigen3::Eigen hybridcal_options PRIVATE fmt::fmt)
