# storage: QtCore + QtSql. File formats (conventions §4) and repositories. Depends on model.
add_library(hybridcal_storage STATIC
  FileError.h NumberFormat.h
  CsvReader.cpp CsvReader.h
  SessionFile.cpp SessionFile.h
  TraceFile.cpp TraceFile.h
  ParameterFile.cpp ParameterFile.h
  StorageError.h
  Database.cpp Database.h
  Schema.cpp Schema.h
  SqlValues.cpp SqlValues.h
  ProfileRepository.cpp ProfileRepository.h
  SessionRepository.cpp SessionRepository.h
  CalibrationRepository.cpp CalibrationRepository.h
  CircularTestRepository.cpp CircularTestRepository.h
  Importers.cpp Importers.h)
target_link_libraries(hybridcal_storage PUBLIC hybridcal_model Qt6::Core Qt6::Sql)
