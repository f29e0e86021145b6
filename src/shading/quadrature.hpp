#pragma once

#include <span>
#include <vector>

// Gauss-Legendre quadrature for the reference integrals (albedo, NDF normalisation).
namespace shadelab::reference {

// integral_lo^hi f(x) dx ~ sum weights[i] f(nodes[i]).
struct QuadratureRule {
    std::vector<double> nodes;
    std::vector<double> weights;
};

// The n-point Gauss-Legendre rule mapped to [lo, hi]: exact for polynomials of degree 2n - 1.
QuadratureRule gaussLegendre(int n, double lo, double hi);

// Composite Gauss-Legendre on [lo, hi] with `nodesPerPanel` nodes on each panel between
// consecutive `breakpoints` inside (lo, hi) (any order; others are ignored). Splitting where
// the integrand has a kink keeps Gauss-Legendre's fast convergence.
QuadratureRule piecewiseGaussLegendre(double lo, double hi, std::span<const double> breakpoints,
                                      int nodesPerPanel);

// Composite Gauss-Legendre on [lo, hi] for integrands with a sharp peak at lo and a long tail
// (microfacet lobes in theta_h): panels end at lo + w, lo + 2w, lo + 4w, ... (geometric
// grading, so the peak and the tail get the same relative resolution) and at every
// `breakpoints` value inside (lo, hi), where the integrand has a kink.
QuadratureRule gradedGaussLegendre(double lo, double hi, double firstWidth, int nodesPerPanel,
                                   std::span<const double> breakpoints = {});

// Appends point - offset, point + offset, then the same with offset / ratio, offset / ratio^2,
// ... (`levels` offsets in all): panels shrinking geometrically towards a point where the
// integrand has a power-law singularity (sqrt-like edges of the visible region), which keeps
// Gauss-Legendre converging fast next to it. Points outside the range are ignored later.
void addGeometricGrading(std::vector<double>& breakpoints, double point, double firstOffset,
                         double ratio, int levels);

}  // namespace shadelab::reference
