#pragma once
/// \file ExpansionResult.h
/// What an expansion reports while it runs (ExplorerProgress) and when it
/// ends (ExpansionResult); both cross threads by value.

#include <cstdint>
#include <string>
#include <vector>

namespace mex {

/// Live numbers of a running expansion.
struct ExplorerProgress {
    int node = 0;            ///< The node being expanded.
    int level = 0;           ///< Level being grown (0-based).
    long samples = 0;        ///< Samples drawn in this expansion.
    long totalSamples = 0;   ///< Samples drawn on this node's roadmap so far.
    int denseVertices = 0;   ///< |G|.
    int sparseVertices = 0;  ///< |S| vertices.
    int sparseEdges = 0;     ///< |S| edges.
    int minima = 0;          ///< Children of the node so far.
    double elapsed = 0.0;    ///< Seconds in this expansion.
    double budget = 0.0;     ///< Time budget (0 when the budget is in samples).
    long sampleBudget = 0;   ///< Sample budget (0 when the budget is in seconds).
    long quietSamples = 0;   ///< Consecutive valid samples the sparse roadmap did not take.
    long saturation = 0;     ///< Quiet samples that end sampling (0: no stopping rule).
    long sampleCap = 0;      ///< Most samples under the stopping rule (0: none).
    int idleRounds = 0;      ///< Rounds in a row that gave no new minima.
    int settleRounds = 0;    ///< Idle rounds that end sampling (0: no stopping rule).
    std::string phase;       ///< "sampling", "simplifying", "minima".
};

/// What one expansion ended with.
struct ExpansionResult {
    enum class Status {
        Found,       ///< New minima were added.
        NoneNew,     ///< A path exists but every minimum found was already known or rejected.
        Infeasible,  ///< No start-goal path on the level within the budget ("infeasible so far").
        Cancelled,   ///< Stopped by the caller; the roadmap keeps what it had.
        TopLevel,    ///< The node lies on the last level: nothing to expand.
        Invalid,     ///< Start or goal is in collision on the level, or a bad node id.
    };
    /// Why sampling ended.
    enum class Stop {
        Budget,     ///< The sample or time budget was spent (no stopping rule).
        Saturated,  ///< The stopping rule: the sparse roadmap stopped growing.
        Settled,    ///< The stopping rule: rounds of new samples gave no new minima.
        Enough,     ///< The stopping rule: N new minima were found.
        SampleCap,  ///< The stopping rule's sample cap.
        TimeCap,    ///< The stopping rule's time cap.
        Cancelled,  ///< The caller stopped it.
    };
    Status status = Status::NoneNew;
    Stop stop = Stop::Budget;  ///< Why sampling ended.
    std::vector<int> added;    ///< Ids of the new minima (still listed as it ends).
    /// Ids of listed minima given a shorter path of their class: a shorter
    /// member found later, polished as the expansion ends (minima it added
    /// among them).
    std::vector<int> improved;
    /// A minimum listed, then found to be of a sibling's class.
    struct Joined {
        int id = 0;    ///< The minimum taken out (MinimumNode::joined).
        int into = 0;  ///< The sibling kept for their class.
    };
    /// Minima that front ends were told of as found, then taken out of the
    /// tree: shortened after they were listed, their paths met a sibling's
    /// class (not in `added` nor `improved`).
    std::vector<Joined> joined;
    long samples = 0;                   ///< Samples drawn.
    int candidates = 0;                 ///< Paths optimized.
    int cyclingHidden = 0;              ///< Cycling minima found and not listed.
    double seconds = 0.0;               ///< Wall time.
    double samplingSeconds = 0.0;       ///< Of which growing the roadmaps.
    double samplingCpuSeconds = 0.0;    ///< Process CPU time while growing them (all threads).
    std::uint64_t collisionChecks = 0;  ///< Collision checks made.
    std::string message;                ///< For the user.
};

/// Name of a status ("found", "infeasible so far", ...).
const char* statusName(ExpansionResult::Status status);
/// Name of a stop reason ("budget", "saturated", "sample cap", ...).
const char* stopName(ExpansionResult::Stop stop);

}  // namespace mex
