#pragma once
/// \file BenchReport.h
/// The tables of `motion-explorer-cli bench`, made from records: one record
/// per (scene, seed) run, so that runs split over machines (`--shard I/N`)
/// give the same tables once merged (`--merge`) as one run on one machine.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "bench/Benchmark.h"

namespace mex {

/// One (scene, seed) run as JSON: the explorer's levels and both baselines.
/// \p file is the scene file, \p header the machine and revision it ran on.
nlohmann::json benchRecord(const std::string& file, const Scene& scene, const BundleSpec& bundle,
                           const ExplorerRun& run, const BaselineRun& a, const BaselineRun& b,
                           const std::string& header);

/// The Markdown table and the summary JSON made from records.
struct BenchTables {
    std::string markdown;    ///< One row per scene and level: medians with min–max.
    nlohmann::json summary;  ///< The same numbers, every ratio the table shows included.
};

/// Tables from \p records in any order (from one run or from shards):
/// scenes in file-name order, seeds in increasing order. \p header heads
/// both (the machines and revisions the records came from).
BenchTables benchTables(std::vector<nlohmann::json> records, const std::string& header);

/// The side-by-side of `bench --peer-table` from benchTables()' summary: per
/// level, our median time to the first minimum against the paper's table
/// and the paper's code on this machine (ReferenceTimes.h), both ratios, and
/// whether the level is \p goal times sooner than each reference it has.
std::string peerTable(const nlohmann::json& summary, double goal = 10.0);

/// Whether run \p index (scene-major over the seeds) belongs to shard
/// \p shard of \p shards (1-based, as in `--shard 2/4`).
bool inShard(size_t index, int shard, int shards);

/// Parses "I/N" with 1 <= I <= N into \p shard and \p shards.
bool parseShard(const std::string& text, int* shard, int* shards);

}  // namespace mex
