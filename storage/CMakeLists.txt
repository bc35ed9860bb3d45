# storage: QtCore + QtSql. File formats (conventions §4) and repositories. Depends on model.
add_library(hybridcal_storage STATIC
  FileError.h NumberFormat.h DisplayText.h DateText.h
  CsvReader.cpp CsvReader.h
  AtomicFile.cpp AtomicFile.h
  LineReader.cpp LineReader.h
  NcWords.cpp NcWords.h
  AxisProgramFile.cpp AxisProgramFile.h
  ToolPathFile.cpp ToolPathFile.h
  RecordingFiles.cpp RecordingFiles.h
  SessionFile.cpp SessionFile.h
  TraceFile.cpp TraceFile.h
  ForeignTrace.cpp ForeignTrace.h
  ParameterFile.cpp ParameterFile.h
  StorageError.h
  Database.cpp Database.h
  DatabaseIdentification.cpp DatabaseIdentification.h
  DatabaseFiles.cpp DatabaseFiles.h
  Schema.cpp Schema.h
  SqlValues.cpp SqlValues.h
  ProfileRepository.cpp ProfileRepository.h
  SessionRepository.cpp SessionRepository.h
  CalibrationLifecycle.cpp CalibrationLifecycle.h
  CalibrationRepository.cpp CalibrationRepository.h
  CircularTestRepository.cpp CircularTestRepository.h
  Importers.cpp Importers.h
  ProfileFile.cpp ProfileFile.h
  StrictJson.cpp StrictJson.h
  Sha256.cpp Sha256.h
  ${CMAKE_SOURCE_DIR}/resources/profiles.qrc)
find_package(OpenSSL REQUIRED) # libcrypto: SHA-256 of stored files (storage/Sha256)
target_link_libraries(hybridcal_storage PUBLIC hybridcal_model Qt6::Core Qt6::Sql PRIVATE OpenSSL::Crypto)
hybridcal_qt_target(hybridcal_storage) # rcc for resources/profiles.qrc
