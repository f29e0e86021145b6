#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace shadelab {

enum class TriangulationMethod {
    single,       // the polygon was already a triangle
    fan,          // convex: a fan from the first corner is exact
    earClipped,   // concave: ear clipping in the polygon's plane
    fallbackFan,  // degenerate or self-intersecting: (part of it) fanned without a valid ear
    tooLarge,     // more than kMaxEarClipVertices corners: fanned to keep time bounded
};

// Splits planar-ish polygons into triangles. Keeps its scratch buffers between calls, so
// triangulating millions of faces allocates only when a face is bigger than any before it.
class Triangulator {
  public:
    // Ear clipping costs O(n^2); beyond this a fan is used instead.
    static constexpr std::size_t kMaxEarClipVertices = 4096;

    // Appends (corners.size() - 2) triangles, as triples of indices into `corners`, to
    // `triangles`. Each keeps the polygon's winding. Does nothing for fewer than 3 corners.
    TriangulationMethod triangulate(std::span<const glm::vec3> corners,
                                    std::vector<std::uint32_t>& triangles);

  private:
    bool projectToPlane(std::span<const glm::vec3> corners);
    bool isEar(std::uint32_t corner);
    void updateReflex(std::uint32_t corner);
    void unlink(std::uint32_t corner);

    std::vector<glm::dvec2> points_;  // corners in the Newell-normal plane, counter-clockwise
    std::vector<std::uint32_t> prev_;
    std::vector<std::uint32_t> next_;
    std::vector<std::uint8_t> reflex_;  // reflex or collinear: cannot be an ear, may block one
    std::size_t remaining_ = 0;
    double slack_ = 0.0;      // distance from an ear's border that still counts as touching
    std::size_t budget_ = 0;  // point-in-triangle tests left before giving up on ear clipping
};

// The Newell normal of a polygon: its direction follows the winding (right-hand rule), its
// length is twice the area of the polygon projected onto the plane it best fits.
glm::dvec3 newellNormal(std::span<const glm::vec3> corners);

}  // namespace shadelab
