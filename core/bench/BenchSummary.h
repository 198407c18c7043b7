#pragma once
/// \file BenchSummary.h
/// Medians over a bench's seeds and the text its tables write them in:
/// the small statistics of BenchReport.cpp, apart so that the report reads
/// as the tables it makes.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mex::bench {

/// Median and range of the defined values (>= 0) of a sample.
struct Summary {
    double median = 0, lo = 0, hi = 0;
    int n = 0;  ///< Values that were defined.
};

/// The Summary of \p v's defined values (negative ones are undefined).
Summary summarize(std::vector<double> v);

/// \p s as {median, min, max, n}; null where no value was defined.
nlohmann::json toJson(const Summary& s);

/// "median (min–max)" with \p prec decimals and \p unit; "-" when empty.
std::string fmt(const Summary& s, int prec = 2, const char* unit = "");

/// Minima joined by the explorer's own test over a level's runs: their sum,
/// and in how many runs (a median would hide a duplicate in a few runs).
std::string joinedText(const std::vector<double>& joined);

/// Median of \p times where a negative time (not reached) counts as never:
/// infinite where half of the runs or more did not reach; NaN without runs.
double medianNeverLast(std::vector<double> times);

/// Times to a set of classes over runs (negative: not reached): the median
/// with the runs that never reached them counted as never ("not reached"
/// where half of them or more did not), the range of the others, and how
/// many did. Empty without runs.
std::string reachedText(const std::vector<double>& times);

/// \p s seconds as the tables write them; "–" where there is no value.
std::string secondsText(double s);

/// A ratio as the tables write it: "12.3×"; "–" where there is none.
std::string timesText(const nlohmann::json& ratio);

}  // namespace mex::bench
