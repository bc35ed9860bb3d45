#pragma once

namespace hc::solver {

/// Ceres reports through glog: without this, a degenerate problem (a reading of 1e-300, a
/// covariance that is rank deficient) writes hundreds of WARNING/ERROR lines to stderr before
/// the program's own one-line reason. Every solver entry point calls it; our summaries carry
/// what Ceres would have said. Idempotent and thread-safe.
void silenceCeresLogging();

} // namespace hc::solver
