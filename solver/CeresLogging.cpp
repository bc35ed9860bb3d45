#include "solver/CeresLogging.h"

#include <glog/logging.h>

#include <mutex>

namespace hc::solver {

void silenceCeresLogging()
{
    static std::once_flag once;
    std::call_once(once, []() {
        // Only FATAL (a broken invariant inside Ceres, which aborts anyway) stays visible.
        FLAGS_minloglevel = google::GLOG_FATAL;
        FLAGS_logtostderr = false;
        FLAGS_alsologtostderr = false;
        FLAGS_stderrthreshold = google::GLOG_FATAL;
    });
}

} // namespace hc::solver
