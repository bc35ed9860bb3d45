#pragma once

#include "core/Job.h"
#include "solver/CircularTest.h"

namespace hc::core {

/// Circular tests before and after compensation on a virtual prototype (wizard "Verify").
struct VerificationJobParams {
    model::Machine truth;
    model::Machine compensation;
    solver::CircleOptions circle;
};

struct VerificationResult {
    solver::CircleSimulation before;
    solver::CircleSimulation after;
};

using VerificationJob = Job<VerificationResult, JobProgress>;
VerificationJob* makeVerificationJob(VerificationJobParams params, QObject* parent = nullptr);

} // namespace hc::core
