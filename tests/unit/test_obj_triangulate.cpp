// Ear clipping in the polygon's own plane, and its fallbacks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "obj_test_support.hpp"
#include "scene/obj/obj_loader.hpp"
#include "scene/obj/triangulate.hpp"

namespace shadelab {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The L-shaped hexagon below, counter-clockwise seen from +z; (1,1) is its one reflex corner.
//   (0,2)-(1,2)
//     |     |
//     |   (1,1)-(2,1)
//     |           |
//   (0,0)-------(2,0)
std::vector<glm::vec2> lShape() {
    return {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
}

double signedArea(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

bool insidePolygon(const glm::dvec2& p, const std::vector<glm::vec2>& polygon) {
    bool inside = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const glm::dvec2 a = polygon[i];
        const glm::dvec2 b = polygon[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
            inside = !inside;
        }
    }
    return inside;
}

// Maps 2D points into a tilted plane, so the projection step is exercised too.
struct TiltedPlane {
    glm::vec3 origin{3.0f, -1.0f, 2.0f};
    glm::vec3 u = glm::normalize(glm::vec3(1, 1, 0));
    glm::vec3 v = glm::normalize(glm::cross(glm::vec3(0.2f, -0.3f, 1.0f), u));

    glm::vec3 operator()(const glm::vec2& p) const { return origin + p.x * u + p.y * v; }
    glm::vec3 normal() const { return glm::cross(u, v); }
};

// Checks a triangulation of `polygon` (counter-clockwise) covers exactly its area, with every
// triangle counter-clockwise and inside it.
void expectExactCover(const std::vector<glm::vec2>& polygon,
                      const std::vector<std::uint32_t>& triangles, double polygonArea,
                      double tolerance = 1e-9) {
    ASSERT_EQ(triangles.size(), 3 * (polygon.size() - 2));
    double total = 0.0;
    for (std::size_t i = 0; i < triangles.size(); i += 3) {
        const glm::dvec2 a = polygon[triangles[i]];
        const glm::dvec2 b = polygon[triangles[i + 1]];
        const glm::dvec2 c = polygon[triangles[i + 2]];
        const double area = signedArea(a, b, c);
        EXPECT_GT(area, 0.0) << "triangle " << i / 3 << " keeps the polygon's winding";
        EXPECT_TRUE(insidePolygon((a + b + c) / 3.0, polygon)) << "triangle " << i / 3;
        total += area;
    }
    EXPECT_NEAR(total, polygonArea, tolerance);
}

TEST(Triangulate, ConcaveLShapeFromEveryStartingCorner) {
    const std::vector<glm::vec2> base = lShape();
    for (std::size_t start = 0; start < base.size(); ++start) {
        SCOPED_TRACE("starting at corner " + std::to_string(start));
        std::vector<glm::vec2> polygon;
        std::vector<glm::vec3> corners;
        const TiltedPlane plane;
        for (std::size_t i = 0; i < base.size(); ++i) {
            polygon.push_back(base[(start + i) % base.size()]);
            corners.push_back(plane(polygon.back()));
        }
        Triangulator triangulator;
        std::vector<std::uint32_t> triangles;
        EXPECT_EQ(triangulator.triangulate(corners, triangles), TriangulationMethod::earClipped);
        EXPECT_EQ(triangles.size(), 12u) << "4 triangles";
        expectExactCover(polygon, triangles, 3.0);
    }
}

TEST(Triangulate, ClockwisePolygonsStayClockwise) {
    std::vector<glm::vec2> polygon = lShape();
    std::vector<glm::vec3> corners;
    for (auto it = polygon.rbegin(); it != polygon.rend(); ++it) {
        corners.push_back(glm::vec3(it->x, it->y, 0.0f));  // clockwise seen from +z
    }
    Triangulator triangulator;
    std::vector<std::uint32_t> triangles;
    triangulator.triangulate(corners, triangles);
    ASSERT_EQ(triangles.size(), 12u);
    double total = 0.0;
    for (std::size_t i = 0; i < triangles.size(); i += 3) {
        const glm::dvec3 n =
            glm::cross(glm::dvec3(corners[triangles[i + 1]] - corners[triangles[i]]),
                       glm::dvec3(corners[triangles[i + 2]] - corners[triangles[i]]));
        EXPECT_LT(n.z, 0.0) << "triangle " << i / 3 << " faces -z like the polygon";
        total += 0.5 * -n.z;
    }
    EXPECT_NEAR(total, 3.0, 1e-9);
}

TEST(Triangulate, ConcaveQuadSplitsAtItsReflexCorner) {
    // An arrowhead: corner 3 is reflex, so the only valid diagonal is 1-3; the fan from corner
    // 0 (diagonal 0-2) would cover the notch.
    const std::vector<glm::vec2> dart = {{0, 0}, {2, 1}, {0, 2}, {0.5f, 1}};
    std::vector<glm::vec3> corners;
    for (const auto& p : dart) {
        corners.push_back({p.x, 0.0f, -p.y});  // in the xz plane, facing +y
    }
    Triangulator triangulator;
    std::vector<std::uint32_t> triangles;
    EXPECT_EQ(triangulator.triangulate(corners, triangles), TriangulationMethod::earClipped);
    double area = 0;
    for (std::size_t i = 0; i < dart.size(); ++i) {
        const auto& a = dart[i];
        const auto& b = dart[(i + 1) % dart.size()];
        area += 0.5 * (double(a.x) * b.y - double(b.x) * a.y);
    }
    ASSERT_GT(area, 0.0);
    expectExactCover(dart, triangles, area);
}

TEST(Triangulate, LargeConvexPolygonIsFanned) {
    std::vector<glm::vec2> polygon;
    std::vector<glm::vec3> corners;
    for (int i = 0; i < 300; ++i) {
        const double angle = 2 * kPi * i / 300;
        polygon.push_back(glm::vec2(std::cos(angle), std::sin(angle)));
        corners.push_back(glm::vec3(polygon.back(), 5.0f));
    }
    Triangulator triangulator;
    std::vector<std::uint32_t> triangles;
    EXPECT_EQ(triangulator.triangulate(corners, triangles), TriangulationMethod::fan);
    const double area = 0.5 * 300 * std::sin(2 * kPi / 300);
    expectExactCover(polygon, triangles, area, 1e-6);  // corners are rounded to float
}

TEST(Triangulate, LargeConcavePolygonIsEarClipped) {
    // A 300-corner star: every other corner is reflex.
    std::vector<glm::vec2> polygon;
    std::vector<glm::vec3> corners;
    for (int i = 0; i < 300; ++i) {
        const double angle = 2 * kPi * i / 300;
        const double radius = i % 2 == 0 ? 1.0 : 0.6;
        polygon.push_back(glm::vec2(radius * std::cos(angle), radius * std::sin(angle)));
        corners.push_back(glm::vec3(polygon.back(), 0.0f));
    }
    Triangulator triangulator;
    std::vector<std::uint32_t> triangles;
    EXPECT_EQ(triangulator.triangulate(corners, triangles), TriangulationMethod::earClipped);
    double area = 0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2 a = polygon[i];
        const glm::dvec2 b = polygon[(i + 1) % polygon.size()];
        area += 0.5 * (a.x * b.y - b.x * a.y);
    }
    expectExactCover(polygon, triangles, area);
}

TEST(Triangulate, LongThinEarsAreNotMistakenForTouchingOnes) {
    // A comb 2046 units wide and 11 high: the last ears are long slivers that pass within a
    // thousandth of a unit of other corners, which must not block them.
    std::vector<glm::vec2> polygon;
    const int teeth = 1023;
    for (int i = 0; i < teeth; ++i) {
        const float x = 2.0f * static_cast<float>(i);
        polygon.insert(polygon.end(), {{x, 10}, {x + 1, 10}, {x + 1, 1}, {x + 2, 1}});
    }
    polygon.insert(polygon.end(), {{2.0f * teeth, -1}, {0, -1}});
    std::reverse(polygon.begin(), polygon.end());  // counter-clockwise
    std::vector<glm::vec3> corners;
    for (const auto& p : polygon) {
        corners.push_back(glm::vec3(p, 0.0f));
    }
    Triangulator triangulator;
    std::vector<std::uint32_t> triangles;
    EXPECT_EQ(triangulator.triangulate(corners, triangles), TriangulationMethod::earClipped);
    expectExactCover(polygon, triangles, teeth * 9.0 + 2.0 * teeth * 2.0, 1e-6);
}

TEST(Triangulate, DegeneratePolygonsTerminateWithAFan) {
    Triangulator triangulator;
    std::vector<std::uint32_t> triangles;
    const std::vector<glm::vec3> collinear = {
        {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
    EXPECT_EQ(triangulator.triangulate(collinear, triangles), TriangulationMethod::fallbackFan);
    EXPECT_EQ(triangles.size(), 9u);

    triangles.clear();
    const std::vector<glm::vec3> samePoint(6, glm::vec3(1, 2, 3));
    EXPECT_EQ(triangulator.triangulate(samePoint, triangles), TriangulationMethod::fallbackFan);
    EXPECT_EQ(triangles.size(), 12u);

    // Self-intersecting: two loops of a figure eight with a net area, so it is not rejected as
    // flat, but no valid ear exists everywhere.
    triangles.clear();
    const std::vector<glm::vec3> tangled = {{0, 0, 0}, {2, 2, 0}, {2, 0, 0},  {0, 2, 0},
                                            {1, 3, 0}, {3, 1, 0}, {-1, 1, 0}, {0, 3, 0}};
    triangulator.triangulate(tangled, triangles);
    EXPECT_EQ(triangles.size(), 3 * (tangled.size() - 2));
    for (const std::uint32_t index : triangles) {
        EXPECT_LT(index, tangled.size());
    }
}

TEST(Triangulate, DuplicateCornersDoNotBreakEarClipping) {
    // A square with a repeated corner and a midpoint on one edge.
    const std::vector<glm::vec3> corners = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0},
                                            {2, 2, 0}, {0, 2, 0}, {0, 1, 0}};
    Triangulator triangulator;
    std::vector<std::uint32_t> triangles;
    triangulator.triangulate(corners, triangles);
    ASSERT_EQ(triangles.size(), 3 * (corners.size() - 2));
    double total = 0.0;
    for (std::size_t i = 0; i < triangles.size(); i += 3) {
        const glm::dvec3 n =
            glm::cross(glm::dvec3(corners[triangles[i + 1]] - corners[triangles[i]]),
                       glm::dvec3(corners[triangles[i + 2]] - corners[triangles[i]]));
        EXPECT_GE(n.z, 0.0);
        total += 0.5 * n.z;
    }
    EXPECT_NEAR(total, 4.0, 1e-9);
}

TEST(Triangulate, PolygonsOverTheLimitAreFannedInBoundedTime) {
    const std::size_t count = Triangulator::kMaxEarClipVertices + 1;
    std::vector<glm::vec3> corners;
    for (std::size_t i = 0; i < count; ++i) {
        const double angle = 2 * kPi * static_cast<double>(i) / static_cast<double>(count);
        corners.push_back(glm::vec3(std::cos(angle), std::sin(angle), 0.0));
    }
    Triangulator triangulator;
    std::vector<std::uint32_t> triangles;
    EXPECT_EQ(triangulator.triangulate(corners, triangles), TriangulationMethod::tooLarge);
    ASSERT_EQ(triangles.size(), 3 * (count - 2));
    EXPECT_EQ(triangles[0], 0u);
    EXPECT_EQ(triangles[3 * (count - 3) + 2], count - 1);
}

TEST(Triangulate, NewellNormalFollowsTheWinding) {
    const std::vector<glm::vec3> square = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
    EXPECT_EQ(newellNormal(square), glm::dvec3(0, 0, 8)) << "twice the area, along +z";
}

TEST(Triangulate, TheLoaderEarClipsConcaveFaces) {
    const Scene scene = loadObjFromText(
        "v 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nv 0 0 0\nv 2 0 0\nf 1 2 3 4 5 6\n", "", "l-shape");
    ASSERT_EQ(scene.triangleCount(), 4u);
    double total = 0.0;
    for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
        const glm::vec3 a = scene.vertices[scene.indices[3 * t]].position;
        const glm::vec3 b = scene.vertices[scene.indices[3 * t + 1]].position;
        const glm::vec3 c = scene.vertices[scene.indices[3 * t + 2]].position;
        const double z = glm::cross(b - a, c - a).z;
        EXPECT_GT(z, 0.0);
        total += 0.5 * z;
        const glm::vec3 centroid = (a + b + c) / 3.0f;
        EXPECT_FALSE(centroid.x > 1.0f && centroid.y > 1.0f) << "inside the notch";
    }
    EXPECT_NEAR(total, 3.0, 1e-6);
}

}  // namespace
}  // namespace shadelab
