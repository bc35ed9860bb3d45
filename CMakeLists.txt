cmake_minimum_required(VERSION 3.25)
project(HybridCal VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(HYBRIDCAL_WERROR "Treat warnings as errors (CI)" OFF)

# Standard, warnings and Qt defines for every target of the project.
add_library(hybridcal_options INTERFACE)
target_compile_options(hybridcal_options INTERFACE
  -Wall -Wextra -pedantic -Wold-style-cast -Wnon-virtual-dtor
  $<$<BOOL:${HYBRIDCAL_WERROR}>:-Werror>)
target_compile_definitions(hybridcal_options INTERFACE
  QT_NO_CAST_FROM_ASCII QT_NO_CONTEXTLESS_CONNECT
  HYBRIDCAL_VERSION="${PROJECT_VERSION}")
target_include_directories(hybridcal_options INTERFACE ${CMAKE_SOURCE_DIR})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(fmt REQUIRED) # compile-time checked messages in model/ and solver/
find_package(Qt6 REQUIRED COMPONENTS Core Sql Widgets PrintSupport Concurrent Test LinguistTools)
find_package(QCustomPlotQt6 REQUIRED)
find_package(benchmark QUIET)

# moc and rcc only where Qt is (model and solver have no Qt): hybridcal_qt_target(T).
function(hybridcal_qt_target target)
  set_target_properties(${target} PROPERTIES AUTOMOC ON AUTORCC ON)
endfunction()

enable_testing()

add_subdirectory(model)
add_subdirectory(solver)
add_subdirectory(storage)
add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(resources)
add_subdirectory(tests)
