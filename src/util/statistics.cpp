#include "util/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace shadelab {

Summary summarize(std::vector<double> samples) {
    Summary summary;
    summary.count = samples.size();
    if (samples.empty()) {
        return summary;
    }
    std::sort(samples.begin(), samples.end());
    const std::size_t n = samples.size();
    summary.median = n % 2 == 1 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
    // Nearest-rank percentile: the smallest sample with at least 95% of samples at or below it.
    const std::size_t rank = std::size_t(std::ceil(0.95 * double(n)));
    summary.p95 = samples[std::max<std::size_t>(rank, 1) - 1];
    summary.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / double(n);
    summary.min = samples.front();
    summary.max = samples.back();
    return summary;
}

}  // namespace shadelab
