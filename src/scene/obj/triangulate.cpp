#include "scene/obj/triangulate.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace shadelab {
namespace {

// Twice the signed area of (a, b, c): positive when counter-clockwise.
double orient(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// A candidate ear's triangle, with each edge's length for distance tests.
struct EarTriangle {
    glm::dvec2 a, b, c;
    double ab, bc, ca;

    EarTriangle(const glm::dvec2& a_, const glm::dvec2& b_, const glm::dvec2& c_)
        : a(a_),
          b(b_),
          c(c_),
          ab(glm::length(b_ - a_)),
          bc(glm::length(c_ - b_)),
          ca(glm::length(a_ - c_)) {}

    // True when `p` is inside or within `slack` of the border. Corners that only touch an ear
    // (such as a reflex corner on its diagonal) must block it, or a zero-area sliver is left.
    bool contains(const glm::dvec2& p, double slack) const {
        return orient(a, b, p) >= -slack * ab && orient(b, c, p) >= -slack * bc &&
               orient(c, a, p) >= -slack * ca;
    }
};

void appendTriangle(std::vector<std::uint32_t>& triangles, std::uint32_t a, std::uint32_t b,
                    std::uint32_t c) {
    triangles.push_back(a);
    triangles.push_back(b);
    triangles.push_back(c);
}

void appendFan(std::size_t count, std::vector<std::uint32_t>& triangles) {
    for (std::uint32_t i = 1; i + 1 < count; ++i) {
        appendTriangle(triangles, 0, i, i + 1);
    }
}

}  // namespace

glm::dvec3 newellNormal(std::span<const glm::vec3> corners) {
    // Relative to the first corner, so models far from the origin keep their precision.
    const glm::dvec3 origin = corners.empty() ? glm::dvec3(0.0) : glm::dvec3(corners[0]);
    glm::dvec3 normal(0.0);
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const glm::dvec3 a = glm::dvec3(corners[i]) - origin;
        const glm::dvec3 b = glm::dvec3(corners[(i + 1) % corners.size()]) - origin;
        normal.x += (a.y - b.y) * (a.z + b.z);
        normal.y += (a.z - b.z) * (a.x + b.x);
        normal.z += (a.x - b.x) * (a.y + b.y);
    }
    return normal;
}

TriangulationMethod Triangulator::triangulate(std::span<const glm::vec3> corners,
                                              std::vector<std::uint32_t>& triangles) {
    const std::size_t count = corners.size();
    if (count < 3) {
        return TriangulationMethod::single;
    }
    if (count == 3) {
        appendTriangle(triangles, 0, 1, 2);
        return TriangulationMethod::single;
    }
    if (count > kMaxEarClipVertices) {
        appendFan(count, triangles);
        return TriangulationMethod::tooLarge;
    }
    if (!projectToPlane(corners)) {
        appendFan(count, triangles);
        return TriangulationMethod::fallbackFan;
    }

    prev_.resize(count);
    next_.resize(count);
    reflex_.resize(count);
    std::size_t reflexCount = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
        prev_[i] = i == 0 ? static_cast<std::uint32_t>(count - 1) : i - 1;
        next_[i] = i + 1 == count ? 0 : i + 1;
    }
    for (std::uint32_t i = 0; i < count; ++i) {
        updateReflex(i);
        reflexCount += reflex_[i];
    }
    if (reflexCount == 0) {
        appendFan(count, triangles);
        return TriangulationMethod::fan;
    }

    // A simple polygon always has an ear, so a whole lap without one means the polygon is
    // degenerate or self-intersecting; the budget caps the worst case of the inner test.
    remaining_ = count;
    budget_ = 16 * count * count;
    TriangulationMethod method = TriangulationMethod::earClipped;
    std::uint32_t corner = 0;
    std::size_t misses = 0;
    while (remaining_ > 3) {
        if (isEar(corner)) {
            const std::uint32_t before = prev_[corner];
            const std::uint32_t after = next_[corner];
            appendTriangle(triangles, before, corner, after);
            unlink(corner);
            updateReflex(before);
            updateReflex(after);
            corner = after;
            misses = 0;
            continue;
        }
        corner = next_[corner];
        if (++misses >= remaining_ || budget_ == 0) {
            method = TriangulationMethod::fallbackFan;
            break;
        }
    }
    // What is left (the last triangle, or the part no ear was found in) as a fan.
    for (std::uint32_t a = next_[corner]; next_[a] != corner; a = next_[a]) {
        appendTriangle(triangles, corner, a, next_[a]);
    }
    return method;
}

bool Triangulator::projectToPlane(std::span<const glm::vec3> corners) {
    const glm::dvec3 normal = newellNormal(corners);
    const double length = glm::length(normal);
    glm::dvec3 low(corners[0]);
    glm::dvec3 high(corners[0]);
    double magnitude = 0.0;
    for (const auto& corner : corners) {
        low = glm::min(low, glm::dvec3(corner));
        high = glm::max(high, glm::dvec3(corner));
        magnitude = std::max({magnitude, std::abs(double(corner.x)), std::abs(double(corner.y)),
                              std::abs(double(corner.z))});
    }
    const glm::dvec3 extent = high - low;
    // Zero area, relative to the polygon's size: collinear or coincident corners.
    if (!(length > 1e-12 * glm::dot(extent, extent))) {
        return false;
    }
    // (u, v, w) right-handed with w along the normal, so the polygon is counter-clockwise in uv.
    const glm::dvec3 w = normal / length;
    const glm::dvec3 helper = std::abs(w.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(helper, w));
    const glm::dvec3 v = glm::cross(w, u);
    const glm::dvec3 origin(corners[0]);
    // The corners are floats: a corner lying exactly on an ear's diagonal comes out up to a few
    // units in the last place off it after rounding, which is all the slack is for. (Tying it
    // to the polygon's size instead would block valid long, thin ears.)
    slack_ = 2.0 * FLT_EPSILON * magnitude;
    points_.resize(corners.size());
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const glm::dvec3 p = glm::dvec3(corners[i]) - origin;
        points_[i] = {glm::dot(p, u), glm::dot(p, v)};
    }
    return true;
}

bool Triangulator::isEar(std::uint32_t corner) {
    if (reflex_[corner]) {
        return false;
    }
    const std::uint32_t before = prev_[corner];
    const std::uint32_t after = next_[corner];
    const glm::dvec2& a = points_[before];
    const glm::dvec2& b = points_[corner];
    const glm::dvec2& c = points_[after];
    const EarTriangle ear(a, b, c);
    // Only reflex corners can lie inside an ear of a simple polygon.
    for (std::uint32_t other = next_[after]; other != before; other = next_[other]) {
        if (!reflex_[other]) {
            continue;
        }
        if (budget_ == 0) {
            return false;
        }
        --budget_;
        const glm::dvec2& p = points_[other];
        if (p != a && p != b && p != c && ear.contains(p, slack_)) {
            return false;
        }
    }
    return true;
}

void Triangulator::updateReflex(std::uint32_t corner) {
    reflex_[corner] =
        orient(points_[prev_[corner]], points_[corner], points_[next_[corner]]) <= 0.0;
}

void Triangulator::unlink(std::uint32_t corner) {
    next_[prev_[corner]] = next_[corner];
    prev_[next_[corner]] = prev_[corner];
    --remaining_;
}

}  // namespace shadelab
