#include "bench/BenchSummary.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace mex::bench {

using nlohmann::json;

Summary summarize(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return x < 0; }), v.end());
    Summary s;
    s.n = static_cast<int>(v.size());
    if (v.empty())
        return s;
    std::sort(v.begin(), v.end());
    s.lo = v.front();
    s.hi = v.back();
    s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    return s;
}

json toJson(const Summary& s) {
    if (s.n == 0)
        return nullptr;
    return {{"median", s.median}, {"min", s.lo}, {"max", s.hi}, {"n", s.n}};
}

std::string fmt(const Summary& s, int prec, const char* unit) {
    if (s.n == 0)
        return "-";
    std::ostringstream o;
    o << std::fixed << std::setprecision(prec) << s.median << unit;
    if (s.hi > s.lo)
        o << " (" << s.lo << "–" << s.hi << ")";
    return o.str();
}

std::string joinedText(const std::vector<double>& joined) {
    if (joined.empty())
        return "";
    double sum = 0.0;
    int runs = 0;
    for (double j : joined) {
        sum += j;
        runs += j > 0 ? 1 : 0;
    }
    std::ostringstream o;
    o << sum;
    if (runs > 0)
        o << " (" << runs << " of " << joined.size() << " runs)";
    return o.str();
}

double medianNeverLast(std::vector<double> times) {
    if (times.empty())
        return std::nan("");
    for (double& t : times)
        if (t < 0)
            t = std::numeric_limits<double>::infinity();
    std::sort(times.begin(), times.end());
    const size_t n = times.size();
    return n % 2 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]);
}

std::string reachedText(const std::vector<double>& times) {
    if (times.empty())
        return "";
    const double median = medianNeverLast(times);
    const Summary s = summarize(times);
    std::ostringstream o;
    if (std::isinf(median))
        o << "not reached";
    else
        o << std::fixed << std::setprecision(3) << median << " s";
    if (s.n > 0 && s.hi > s.lo)
        o << std::fixed << std::setprecision(3) << " (" << s.lo << "–" << s.hi << ")";
    if (s.n < static_cast<int>(times.size()))
        o << " [" << s.n << " of " << times.size() << " runs]";
    return o.str();
}

std::string secondsText(double s) {
    if (s < 0)
        return "–";
    std::ostringstream o;
    o << std::setprecision(3) << s << " s";
    return o.str();
}

std::string timesText(const json& ratio) {
    if (ratio.is_null())
        return "–";
    std::ostringstream o;
    o << std::fixed << std::setprecision(ratio.get<double>() < 10 ? 2 : 1) << ratio.get<double>()
      << "×";
    return o.str();
}

}  // namespace mex::bench
