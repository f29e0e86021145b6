#include "shading/quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

namespace shadelab::reference {
namespace {

// Legendre polynomial P_n(x) and its derivative, by the three-term recurrence.
void legendre(int n, double x, double& value, double& derivative) {
    double previous = 1.0;
    double current = x;
    for (int k = 2; k <= n; ++k) {
        const double next = ((2.0 * k - 1.0) * x * current - (k - 1.0) * previous) / k;
        previous = current;
        current = next;
    }
    value = current;
    derivative = n * (x * current - previous) / (x * x - 1.0);
}

// The rule on [-1, 1], nodes ascending. Rules are rebuilt for every ring of the albedo
// integrals, so the Newton iterations run once per n and thread.
const QuadratureRule& unitGaussLegendre(int n) {
    thread_local std::map<int, QuadratureRule> cache;
    auto [it, inserted] = cache.try_emplace(n);
    QuadratureRule& rule = it->second;
    if (!inserted) {
        return rule;
    }
    rule.nodes.resize(n);
    rule.weights.resize(n);
    for (int i = 0; i < n; ++i) {
        // Newton's method on P_n from the classic asymptotic guess of the i-th root.
        double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
        double value = 0.0;
        double derivative = 1.0;
        for (int iteration = 0; iteration < 100; ++iteration) {
            legendre(n, x, value, derivative);
            const double step = value / derivative;
            x -= step;
            if (std::abs(step) < 1e-16) {
                break;
            }
        }
        legendre(n, x, value, derivative);
        rule.nodes[i] = -x;
        rule.weights[i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
    }
    return rule;
}

}  // namespace

QuadratureRule gaussLegendre(int n, double lo, double hi) {
    if (n < 1) {
        throw std::invalid_argument("Gauss-Legendre rule needs at least one node");
    }
    const QuadratureRule& unit = unitGaussLegendre(n);
    const double halfLength = 0.5 * (hi - lo);
    const double middle = 0.5 * (hi + lo);
    QuadratureRule rule;
    rule.nodes.reserve(n);
    rule.weights.reserve(n);
    for (int i = 0; i < n; ++i) {
        rule.nodes.push_back(middle + halfLength * unit.nodes[i]);
        rule.weights.push_back(halfLength * unit.weights[i]);
    }
    return rule;
}

QuadratureRule piecewiseGaussLegendre(double lo, double hi, std::span<const double> breakpoints,
                                      int nodesPerPanel) {
    std::vector<double> ends;
    for (double b : breakpoints) {
        if (b > lo && b < hi) {
            ends.push_back(b);
        }
    }
    ends.push_back(hi);
    std::sort(ends.begin(), ends.end());

    QuadratureRule rule;
    double start = lo;
    for (double end : ends) {
        if (end <= start) {
            continue;  // a repeated breakpoint
        }
        const QuadratureRule panel = gaussLegendre(nodesPerPanel, start, end);
        rule.nodes.insert(rule.nodes.end(), panel.nodes.begin(), panel.nodes.end());
        rule.weights.insert(rule.weights.end(), panel.weights.begin(), panel.weights.end());
        start = end;
    }
    return rule;
}

QuadratureRule gradedGaussLegendre(double lo, double hi, double firstWidth, int nodesPerPanel,
                                   std::span<const double> breakpoints) {
    if (!(firstWidth > 0.0) || !(hi > lo)) {
        throw std::invalid_argument("graded rule needs hi > lo and a positive first width");
    }
    std::vector<double> ends(breakpoints.begin(), breakpoints.end());
    for (double width = firstWidth; lo + width < hi; width *= 2.0) {
        ends.push_back(lo + width);
    }
    return piecewiseGaussLegendre(lo, hi, ends, nodesPerPanel);
}

void addGeometricGrading(std::vector<double>& breakpoints, double point, double firstOffset,
                         double ratio, int levels) {
    double offset = firstOffset;
    for (int level = 0; level < levels; ++level, offset /= ratio) {
        breakpoints.push_back(point - offset);
        breakpoints.push_back(point + offset);
    }
}

}  // namespace shadelab::reference
