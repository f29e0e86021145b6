#include "scene/environment.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "io/environment_file.hpp"

namespace shadelab {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr std::uint32_t kW = kEnvironmentWidth;
constexpr std::uint32_t kH = kEnvironmentHeight;

// ---- Preetham, Shirley, Smits 1999 -------------------------------------------------------

constexpr double kTurbidity = 2.5;  // a clear sky
// Radiance units: the zenith's luminance is 0.2, so that the sky, the sun-lit ground and
// lit white surfaces stay near or below 1, which the output pass shows without clipping.
constexpr double kZenithLuminance = 0.2;

struct Perez {
    double a, b, c, d, e;
};

// Distribution coefficients of luminance Y and chromaticities x, y (the paper's Appendix A.2).
Perez perezY(double t) {
    return {0.1787 * t - 1.4630, -0.3554 * t + 0.4275, -0.0227 * t + 5.3251, 0.1206 * t - 2.5771,
            -0.0670 * t + 0.3703};
}
Perez perezX(double t) {
    return {-0.0193 * t - 0.2592, -0.0665 * t + 0.0008, -0.0004 * t + 0.2125, -0.0641 * t - 0.8989,
            -0.0033 * t + 0.0452};
}
Perez perezYChroma(double t) {
    return {-0.0167 * t - 0.2608, -0.0950 * t + 0.0092, -0.0079 * t + 0.2102, -0.0441 * t - 1.6537,
            -0.0109 * t + 0.0529};
}

// F(theta, gamma) = (1 + A e^(B / cos theta)) (1 + C e^(D gamma) + E cos^2 gamma): theta from
// the zenith, gamma from the sun.
double perez(const Perez& p, double cosTheta, double gamma) {
    const double cosGamma = std::cos(gamma);
    return (1.0 + p.a * std::exp(p.b / cosTheta)) *
           (1.0 + p.c * std::exp(p.d * gamma) + p.e * cosGamma * cosGamma);
}

// Zenith chromaticity (Appendix A.2), sun at zenith angle thetaS.
double zenithChroma(const double (&m)[3][4], double t, double thetaS) {
    const double s[4] = {thetaS * thetaS * thetaS, thetaS * thetaS, thetaS, 1.0};
    double rows[3] = {0.0, 0.0, 0.0};
    for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < 4; ++k) {
            rows[r] += m[r][k] * s[k];
        }
    }
    return t * t * rows[0] + t * rows[1] + rows[2];
}

glm::dvec3 xyYToLinearSrgb(double x, double y, double luminance) {
    const double bigX = x / y * luminance;
    const double bigZ = (1.0 - x - y) / y * luminance;
    return glm::max(glm::dvec3(3.2406 * bigX - 1.5372 * luminance - 0.4986 * bigZ,
                               -0.9689 * bigX + 1.8758 * luminance + 0.0415 * bigZ,
                               0.0557 * bigX - 0.2040 * luminance + 1.0570 * bigZ),
                    glm::dvec3(0.0));
}

class PreethamSky {
  public:
    explicit PreethamSky(const glm::dvec3& sun) : sun_(sun) {
        const double t = kTurbidity;
        thetaS_ = std::acos(std::clamp(sun.y, 0.0, 1.0));
        static const double kX[3][4] = {{0.00166, -0.00375, 0.00209, 0.0},
                                        {-0.02903, 0.06377, -0.03202, 0.00394},
                                        {0.11693, -0.21196, 0.06052, 0.25886}};
        static const double kY[3][4] = {{0.00275, -0.00610, 0.00317, 0.0},
                                        {-0.04214, 0.08970, -0.04153, 0.00516},
                                        {0.15346, -0.26756, 0.06670, 0.26688}};
        zenithX_ = zenithChroma(kX, t, thetaS_);
        zenithY_ = zenithChroma(kY, t, thetaS_);
        pY_ = perezY(t);
        pX_ = perezX(t);
        pYc_ = perezYChroma(t);
    }

    // Radiance towards `direction` (above the horizon).
    glm::dvec3 radiance(const glm::dvec3& direction) const {
        const double cosTheta = std::max(direction.y, 1e-4);
        const double gamma = std::acos(std::clamp(glm::dot(direction, sun_), -1.0, 1.0));
        const double luminance =
            kZenithLuminance * perez(pY_, cosTheta, gamma) / perez(pY_, 1.0, thetaS_);
        const double x = zenithX_ * perez(pX_, cosTheta, gamma) / perez(pX_, 1.0, thetaS_);
        const double y = zenithY_ * perez(pYc_, cosTheta, gamma) / perez(pYc_, 1.0, thetaS_);
        return xyYToLinearSrgb(x, y, luminance);
    }

  private:
    glm::dvec3 sun_;
    double thetaS_ = 0.0;
    double zenithX_ = 0.0;
    double zenithY_ = 0.0;
    Perez pY_{}, pX_{}, pYc_{};
};

// The sun: a disk of angular radius 1.5 degrees (the real sun's 0.27 would be smaller than a
// texel of the map), of uniform radiance, giving irradiance kSunIrradiance at normal
// incidence, about four times the sky's on a horizontal surface.
constexpr double kSunRadius = 1.5 * kPi / 180.0;
constexpr double kSunIrradiance = 4.0;
const glm::dvec3 kSunColor{1.0, 0.93, 0.85};
constexpr double kGroundAlbedo = 0.2;

double texelSolidAngle(std::uint32_t row) {
    const double theta0 = kPi * row / kH;
    const double theta1 = kPi * (row + 1) / kH;
    return 2.0 * kPi / kW * (std::cos(theta0) - std::cos(theta1));
}

// ---- Resampling to the fixed map size ----------------------------------------------------

// One axis, `count` lines of `srcSize` samples -> `dstSize`: the exact box average over each
// output texel's footprint when shrinking (a small bright sun keeps its energy), linear
// interpolation when growing. `wrap`: the axis is periodic (u).
std::vector<glm::dvec3> resampleAxis(const std::vector<glm::dvec3>& source, std::uint32_t srcSize,
                                     std::uint32_t dstSize, std::uint32_t count,
                                     std::size_t sampleStride, std::size_t lineStride,
                                     std::size_t dstSampleStride, std::size_t dstLineStride,
                                     std::size_t dstTotal, bool wrap) {
    std::vector<glm::dvec3> out(dstTotal, glm::dvec3(0.0));
    const double scale = double(srcSize) / double(dstSize);
    for (std::uint32_t line = 0; line < count; ++line) {
        const auto at = [&](long long i) {
            if (wrap) {
                i = ((i % srcSize) + srcSize) % srcSize;
            } else {
                i = std::clamp<long long>(i, 0, srcSize - 1);
            }
            return source[line * lineStride + std::size_t(i) * sampleStride];
        };
        for (std::uint32_t o = 0; o < dstSize; ++o) {
            glm::dvec3 value(0.0);
            if (scale >= 1.0) {
                const double begin = o * scale;
                const double end = begin + scale;
                for (auto i = (long long)std::floor(begin); double(i) < end; ++i) {
                    const double overlap =
                        std::min(end, double(i + 1)) - std::max(begin, double(i));
                    if (overlap > 0.0) {
                        value += overlap * at(i);
                    }
                }
                value /= scale;
            } else {
                const double x = (o + 0.5) * scale - 0.5;
                const double x0 = std::floor(x);
                const double f = x - x0;
                value = (1.0 - f) * at((long long)x0) + f * at((long long)x0 + 1);
            }
            out[line * dstLineStride + o * dstSampleStride] = value;
        }
    }
    return out;
}

EnvironmentMap resampled(const FloatImage& image) {
    const std::uint32_t w = image.width;
    const std::uint32_t h = image.height;
    std::vector<glm::dvec3> source(std::size_t(w) * h);
    for (std::size_t i = 0; i < source.size(); ++i) {
        source[i] = {image.rgb[3 * i], image.rgb[3 * i + 1], image.rgb[3 * i + 2]};
    }
    // Rows first (w -> kW, h rows), then columns (h -> kH, kW columns).
    const auto rows = resampleAxis(source, w, kW, h, 1, w, 1, kW, std::size_t(kW) * h, true);
    const auto both = resampleAxis(rows, h, kH, kW, kW, 1, kW, 1, std::size_t(kW) * kH, false);
    EnvironmentMap map;
    map.texels.resize(both.size());
    for (std::size_t i = 0; i < both.size(); ++i) {
        map.texels[i] = glm::vec4(glm::vec3(both[i]), 1.0f);
    }
    return map;
}

}  // namespace

glm::dvec2 equirectUv(const glm::dvec3& d) {
    return {0.5 + std::atan2(d.x, -d.z) / (2.0 * kPi), std::acos(std::clamp(d.y, -1.0, 1.0)) / kPi};
}

glm::dvec3 equirectDirection(const glm::dvec2& uv) {
    const double phi = (uv.x - 0.5) * 2.0 * kPi;
    const double theta = uv.y * kPi;
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

glm::dvec3 toMapFrame(const glm::dvec3& d, double degrees) {
    // The map turned by +angle about +Y: look up the world direction turned by -angle.
    const double angle = -degrees * kPi / 180.0;
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    return {c * d.x + s * d.z, d.y, -s * d.x + c * d.z};
}

glm::dvec3 sampleBilinear(const EnvironmentMap& map, const glm::dvec3& direction) {
    const glm::dvec2 uv = equirectUv(direction);
    const double x = uv.x * kW - 0.5;
    const double y = uv.y * kH - 0.5;
    const double x0 = std::floor(x);
    const double y0 = std::floor(y);
    const double fx = x - x0;
    const double fy = y - y0;
    const auto texel = [&](long long i, long long j) {
        i = ((i % kW) + kW) % kW;
        j = std::clamp<long long>(j, 0, kH - 1);
        return glm::dvec3(glm::vec3(map.texels[std::size_t(j) * kW + std::size_t(i)]));
    };
    const auto i0 = (long long)x0;
    const auto j0 = (long long)y0;
    return (1 - fy) * ((1 - fx) * texel(i0, j0) + fx * texel(i0 + 1, j0)) +
           fy * ((1 - fx) * texel(i0, j0 + 1) + fx * texel(i0 + 1, j0 + 1));
}

EnvironmentMap makeSky(const glm::vec3& sunDirection) {
    const glm::dvec3 sun = glm::normalize(glm::dvec3(sunDirection));
    const PreethamSky sky(sun);
    const double sunSolidAngle = 2.0 * kPi * (1.0 - std::cos(kSunRadius));
    const glm::dvec3 sunRadiance = kSunIrradiance / sunSolidAngle * kSunColor;
    const double cosSunRadius = std::cos(kSunRadius);
    const double nearSun = std::cos(kSunRadius + 4.0 * kPi / kH);

    std::vector<glm::dvec3> texels(std::size_t(kW) * kH, glm::dvec3(0.0));
    glm::dvec3 groundIrradiance(0.0);  // sky + sun on a horizontal plane
    for (std::uint32_t j = 0; j < kH / 2; ++j) {
        for (std::uint32_t i = 0; i < kW; ++i) {
            const glm::dvec3 d = equirectDirection({(i + 0.5) / kW, (j + 0.5) / kH});
            glm::dvec3 value = sky.radiance(d);
            // Texels near the sun: the disk's covered fraction, from 8 x 8 sub-samples.
            if (glm::dot(d, sun) > nearSun) {
                int inside = 0;
                for (int sy = 0; sy < 8; ++sy) {
                    for (int sx = 0; sx < 8; ++sx) {
                        const glm::dvec3 s = equirectDirection(
                            {(i + (sx + 0.5) / 8) / kW, (j + (sy + 0.5) / 8) / kH});
                        inside += glm::dot(s, sun) >= cosSunRadius ? 1 : 0;
                    }
                }
                value += inside / 64.0 * sunRadiance;
            }
            texels[std::size_t(j) * kW + i] = value;
            groundIrradiance += value * std::max(d.y, 0.0) * texelSolidAngle(j);
        }
    }
    // Below the horizon: a Lambertian ground of albedo 0.2 under that irradiance.
    const glm::dvec3 ground = kGroundAlbedo * groundIrradiance / kPi;
    for (std::size_t t = std::size_t(kW) * (kH / 2); t < texels.size(); ++t) {
        texels[t] = ground;
    }
    EnvironmentMap map;
    map.texels.resize(texels.size());
    for (std::size_t t = 0; t < texels.size(); ++t) {
        map.texels[t] = glm::vec4(glm::vec3(texels[t]), 1.0f);
    }
    return map;
}

EnvironmentMap buildEnvironmentMap(const EnvironmentSettings& settings) {
    switch (settings.kind) {
        case EnvironmentKind::Sky:
            return makeSky(settings.sunDirection);
        case EnvironmentKind::Uniform: {
            EnvironmentMap map;
            map.texels.assign(std::size_t(kW) * kH, glm::vec4(settings.uniformRadiance, 1.0f));
            return map;
        }
        case EnvironmentKind::File:
            return resampled(readEnvironmentFile(settings.file));
        case EnvironmentKind::None:
            break;
    }
    return {};
}

}  // namespace shadelab
