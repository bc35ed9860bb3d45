#pragma once

// Compensating a program (machine-io §4) as one use case, file to file: read the tool path,
// compensate it on the model, write the axis program -- the `compensate` command runs it
// directly, the window as a job with progress and Cancel. Nothing replaces the target unless
// the whole path was compensated.

#include "core/Job.h"
#include "solver/ToolPathCompensation.h"
#include "storage/ToolPathFile.h"

#include <QString>

#include <atomic>
#include <expected>
#include <functional>

namespace hc::core {

struct CompensateParams {
    QString input;                 ///< the tool path (CSV, G-code subset, APT CL)
    QString output;                ///< the axis program to write
    model::Machine machine;        ///< the model (nominal errors: the uncompensated program)
    QString modelLabel;            ///< for the program's metadata: the model file or calibration
    QString profileLabel;          ///< for the program's metadata: the profile
    solver::ToolPathCompensationOptions options;
};

struct CompensateResult {
    solver::ToolPathCompensationSummary summary;
    storage::ToolPathFormat format = storage::ToolPathFormat::GCode;
    bool feedGiven = false;
    double seconds = 0; ///< wall time of the whole run
};

struct CompensateFailure {
    QString message;   ///< one line, naming the file and the input line where there is one
    int exitCode = 2;  ///< 2: the input cannot be run (or was canceled), 1: the computation failed
};

QString toolPathFormatName(storage::ToolPathFormat format);

/// Read, compensate, write. `onProgress` gets bytes read of the input's size now and then;
/// `cancel`, when set, stops the run before anything is written.
std::expected<CompensateResult, CompensateFailure> compensateProgram(const CompensateParams& params,
                                                                     const storage::ToolPathProgress& onProgress = {},
                                                                     const std::atomic_bool* cancel = nullptr);

/// The same on a worker thread: progress in per mille of the input read, Cancel before the
/// program is committed (a committed program is reported as done: CancelPolicy::KeepCommitted).
using CompensateJob = Job<CompensateResult, JobProgress>;
CompensateJob* makeCompensateJob(CompensateParams params, QObject* parent = nullptr);

} // namespace hc::core
