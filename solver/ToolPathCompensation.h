#pragma once

// Compensated tool paths (machine-io §4): each intended pose of a tool path -- the input points
// and, between two of them, position linear and tool axis by spherical linear interpolation --
// is reached by the compensated inverse kinematics of the model, and blocks are inserted
// (adaptively: a failing block is split into as many parts as its deviation, which scales with
// the square of the length, asks for; a part that still fails is split again) until, under the
// controller's linear interpolation of the axis words, the model's tool tip stays within the
// tolerance of the intended segment and its tool axis within the angle tolerance. Streaming:
// constant memory on any path length; parallel over chunks of the path with output identical
// for any number of threads. Qt-free.

#include "model/AxisProgram.h"
#include "model/Kinematics.h"
#include "model/ToolPath.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <deque>
#include <expected>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>

namespace hc::solver {

/// The work-piece set-up in frame A: origin (mm) and rotations a, b, c (deg) about x, then y,
/// then z (fixed axes: R = Rz(c) Ry(b) Rx(a)).
struct WorkpieceFrame {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Vector3d rotationDeg = Eigen::Vector3d::Zero();

    Eigen::Matrix3d rotation() const;
    /// Tool tip in frame A of a work-piece position.
    Eigen::Vector3d toFrameA(const Eigen::Vector3d& position) const { return origin + rotation() * position; }
    /// Approach vector w in frame A of a CAM tool vector (tip towards spindle): w = −R t/|t|.
    Eigen::Vector3d approach(const Eigen::Vector3d& toolVector) const { return -(rotation() * toolVector).normalized(); }
};

struct ToolPathCompensationOptions {
    WorkpieceFrame frame;
    double toleranceUm = 1.0;            ///< tool tip from the intended segment, on the model
    double angleToleranceArcsec = 10.0;  ///< tool axis from the intended one, on the model
    int threads = 1;
    double defaultFeedMmPerMin = 1000.0; ///< for points without a feed (a CSV without the feed column)
    int chunkItems = 512;                ///< items a worker takes at once (fixed: the output does not depend on threads)
    int maxDepth = 24;                   ///< bisections of one input segment at most (a split into n parts counts as ceil(log2 n))
    double maxTheta4StepDeg = 45.0;      ///< θ4 may not move more within one block: more is a jump through the singularity
    model::RapidRates rapidRates;

    /// Empty when usable, otherwise why not.
    std::string validate() const;
};

/// Why a program was refused.
struct ToolPathError {
    enum class Kind {
        Input,       ///< the path cannot be run: outside the strokes/wrist limit, through the singularity (exit 2)
        Computation, ///< inverse kinematics or the tolerance could not be met (exit 1)
        Output,      ///< the block sink failed (writing the program)
    };
    Kind kind = Kind::Input;
    int line = 0; ///< the input line (0: none)
    std::string message;
};

struct ToolPathCompensationSummary {
    std::int64_t inputItems = 0;
    std::int64_t inputPoints = 0;
    std::int64_t outputBlocks = 0;   ///< every block given to the sink
    std::int64_t motionBlocks = 0;   ///< of which G00/G01
    std::int64_t insertedBlocks = 0; ///< motion blocks between input points
    double maxChordDeviationUm = 0;
    double maxAngleDeviationArcsec = 0;
    double runSeconds = 0;           ///< the program's run time at the programmed feeds
};

/// An intended pose of the path: tool tip and unit approach vector in frame A.
struct IntendedPose {
    Eigen::Vector3d q;
    Eigen::Vector3d w;
};

/// Spherical linear interpolation of unit vectors (a, b not opposite).
Eigen::Vector3d slerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t);

/// How far the motion of one block, under linear interpolation of its axis words from `from` to
/// `to`, leaves the intended sub-segment [start, end] on `machine` (the block's ends are the
/// inverse kinematics of start and end). Estimated from the poses at two interior points; see
/// the .cpp for why that is enough.
struct BlockDeviation {
    double chordUm = 0;
    double angleArcsec = 0;
    bool ok = false; ///< false when a pose could not be evaluated
};
BlockDeviation blockDeviation(const model::Machine& machine, const model::AxisValues& from, const model::AxisValues& to,
                              const Eigen::Vector3d& centralLegFrom, const Eigen::Vector3d& centralLegTo, const IntendedPose& start,
                              const IntendedPose& end);

/// Streams a tool path into an axis program: add() each item in order, then finish(). Blocks
/// reach `sink` in program order from the calling thread. After an error nothing more is done;
/// the caller then does not commit what the sink wrote.
class ToolPathCompensator final {
public:
    using BlockSink = std::function<std::expected<void, std::string>(const model::AxisBlock&)>;

    ToolPathCompensator(model::Machine machine, ToolPathCompensationOptions options, BlockSink sink);
    ~ToolPathCompensator();
    ToolPathCompensator(const ToolPathCompensator&) = delete;
    ToolPathCompensator& operator=(const ToolPathCompensator&) = delete;

    std::expected<void, ToolPathError> add(const model::ToolPathItem& item);
    std::expected<ToolPathCompensationSummary, ToolPathError> finish();

    struct Chunk;
    struct ChunkResult;

private:
    std::expected<void, ToolPathError> submitChunk();
    std::expected<void, ToolPathError> mergeOldest();

    model::Machine m_machine;
    ToolPathCompensationOptions m_options;
    BlockSink m_sink;
    std::unique_ptr<Chunk> m_current;
    std::deque<std::future<ChunkResult>> m_pending;
    std::deque<std::unique_ptr<Chunk>> m_pendingChunks; ///< kept for a recomputation at the merge
    struct MergeState;
    std::unique_ptr<MergeState> m_state;
    std::optional<ToolPathError> m_error;
};

/// The whole path at once (tests, small paths): the blocks into `sink`.
std::expected<ToolPathCompensationSummary, ToolPathError> compensateToolPath(const model::Machine& machine,
                                                                             const std::vector<model::ToolPathItem>& items,
                                                                             const ToolPathCompensationOptions& options,
                                                                             const ToolPathCompensator::BlockSink& sink);

} // namespace hc::solver
