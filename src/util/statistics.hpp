#pragma once

#include <vector>

namespace shadelab {

struct Summary {
    std::size_t count = 0;
    double median = 0.0;
    double p95 = 0.0;  // 95th percentile (nearest rank)
    double mean = 0.0;
    double min = 0.0;
    double max = 0.0;
};

// Summary of `samples` (all zero for none).
Summary summarize(std::vector<double> samples);

}  // namespace shadelab
