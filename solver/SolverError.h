#pragma once

#include <string>

namespace hc::solver {

/// Why a solver call could not produce its result, in words a user can act on.
struct SolverError {
    std::string message;
};

} // namespace hc::solver
