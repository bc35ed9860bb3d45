#pragma once

#include "storage/ForeignTrace.h"
#include "storage/Records.h"
#include "solver/CircularAnalysis.h"

#include <QString>

#include <expected>

namespace hc::core {

/// The ISO 230-4 figures stored with a circular test.
storage::CircularFigures circularFigures(const solver::CircularAnalysis& analysis);

/// A trace file read, validated and analysed, ready to store (profile and calibration still to
/// set). Nothing touches a database, so a refused file changes nothing.
std::expected<storage::CircularTestRecord, QString> prepareTraceImport(const QString& path);
/// The same for another instrument's file (and optionally a second one, the other direction).
std::expected<storage::CircularTestRecord, QString> prepareForeignTraceImport(const QString& path, const storage::ForeignTraceMapping& mapping,
                                                                              const QString& secondPath = {});

} // namespace hc::core
