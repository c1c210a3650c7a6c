// SPDX-License-Identifier: Apache-2.0
// Scene::addCurvedDistractors: seeded filled circles, ellipses and cables painted on every face
// of a scene, the curved edges a line-image detector must not report as lines.
#include <algorithm>
#include <cmath>

#include "opencv2/omnilines/synthetic_scene.hpp"
#include "simulation/synthetic_scene_painter.hpp"

namespace cv {
namespace omnilines {

using namespace scene_detail;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMargin = 0.01;  // every shape stays this far (metres) inside its face

void check(bool ok, const char* what) {
    if (!ok) CV_Error_(Error::StsBadArg, ("CurvedDistractorParams: %s", what));
}

void validate(const CurvedDistractorParams& p) {
    check(std::isfinite(p.density) && p.density >= 0 && p.density <= 100,
          "density must be in [0, 100] shapes per square metre");
    check(std::isfinite(p.cableShare) && p.cableShare >= 0 && p.cableShare <= 1,
          "cableShare must be in [0, 1]");
    check(std::isfinite(p.minRadius) && std::isfinite(p.maxRadius) && p.minRadius > 0 &&
              p.minRadius <= p.maxRadius,
          "the radii must satisfy 0 < minRadius <= maxRadius");
    check(std::isfinite(p.minCableHalfWidth) && std::isfinite(p.maxCableHalfWidth) &&
              p.minCableHalfWidth > 0 && p.minCableHalfWidth <= p.maxCableHalfWidth,
          "the cable half-widths must satisfy 0 < minCableHalfWidth <= maxCableHalfWidth");
    check(std::isfinite(p.minContrast) && std::isfinite(p.maxContrast) && p.minContrast >= 0 &&
              p.minContrast <= p.maxContrast && p.maxContrast <= 255,
          "the contrasts must satisfy 0 <= minContrast <= maxContrast <= 255");
}

//! Draws the shapes of one face; @p under paints the face as it was before any distractor.
class FaceDecorator {
  public:
    FaceDecorator(const CurvedDistractorParams& p, RNG& rng, const SceneFace& original)
        : p_(p), rng_(rng), under_(original, false), ext_(original.extent) {}

    //! A grey level differing from the one under @p ab by a random contrast.
    double contrasted(Point2d ab) {
        const double g0 = under_.intensityAt(ab);
        const double contrast = rng_.uniform(p_.minContrast, p_.maxContrast);
        const double sign = rng_.uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0;
        double g = g0 + sign * contrast;
        if (g < 8 || g > 247) g = g0 - sign * contrast;
        return std::min(255.0, std::max(0.0, g));
    }

    double logUniform(double lo, double hi) {
        return lo == hi ? lo : std::exp(rng_.uniform(std::log(lo), std::log(hi)));
    }

    //! A circle or ellipse inside the face, or false if the face is too small for it.
    bool ellipse(SceneEllipse& e) {
        const double r = logUniform(p_.minRadius, p_.maxRadius);
        const bool circle = rng_.uniform(0.0, 1.0) < 0.5;
        const double ratio = circle ? 1.0 : rng_.uniform(1.3, 3.0);
        const double angle = circle ? 0.0 : rng_.uniform(0.0, 180.0);
        const double c = std::cos(angle * kPi / 180), s = std::sin(angle * kPi / 180);
        double ra = r, rb = r / ratio;
        double ex = std::sqrt(ra * ra * c * c + rb * rb * s * s);
        double ey = std::sqrt(ra * ra * s * s + rb * rb * c * c);
        // Shrink it to fit the face if needed.
        const double fit =
            std::min({1.0, (0.5 * ext_.width - kMargin) / ex, (0.5 * ext_.height - kMargin) / ey});
        const double u = rng_.uniform(0.0, 1.0), v = rng_.uniform(0.0, 1.0);
        if (fit < 0.1) return false;
        ra *= fit;
        rb *= fit;
        ex *= fit;
        ey *= fit;
        e.center = Point2d(ext_.x + kMargin + ex + u * (ext_.width - 2 * (kMargin + ex)),
                           ext_.y + kMargin + ey + v * (ext_.height - 2 * (kMargin + ey)));
        e.semiAxes = Size2d(ra, rb);
        e.angleDegrees = angle;
        e.label = circle ? "circle" : "ellipse";
        e.intensity = contrasted(e.center);
        return true;
    }

    /** A cable: on a vertical face (axis 0 or 1) a catenary along the horizontal coordinate a,
        hanging in b = z; on the floor or ceiling a sinusoid along the longer face coordinate. */
    bool cable(int axis, SceneCable& k) {
        const double hw = logUniform(p_.minCableHalfWidth, p_.maxCableHalfWidth);
        const bool vertical = axis != 2;
        k.along = vertical ? 0 : (ext_.height > ext_.width ? 1 : 0);
        const double t0 = k.along == 0 ? ext_.x : ext_.y;
        const double tLen = k.along == 0 ? ext_.width : ext_.height;
        const double s0 = k.along == 0 ? ext_.y : ext_.x;
        const double sLen = k.along == 0 ? ext_.height : ext_.width;
        const double u = rng_.uniform(0.0, 1.0), v = rng_.uniform(0.0, 1.0);
        const double pad = kMargin + 3 * hw;  // the band is at most ~2.4 hw thick across
        double L = vertical ? rng_.uniform(1.5, 5.0) : rng_.uniform(2.0, 8.0);
        L = std::min(L, tLen - 2 * pad);
        if (L < 0.3) return false;
        k.start = t0 + pad + u * (tLen - 2 * pad - L);
        k.end = k.start + L;
        k.halfWidth = hw;
        if (vertical) {
            k.sag = std::min(L * rng_.uniform(0.03, 0.25), sLen - 2 * pad - 0.05);
            if (k.sag < 0.02) return false;
            // The hooks (the top) at base, the lowest point at base - sag.
            k.base = s0 + pad + k.sag + v * (sLen - 2 * pad - k.sag);
        } else {
            k.amplitude = std::min(rng_.uniform(0.05, 0.35), 0.5 * sLen - pad - 0.05);
            k.wavelength = rng_.uniform(1.0, 4.0);
            k.phase = rng_.uniform(0.0, 2 * kPi);
            if (k.amplitude < 0.02) return false;
            k.base = s0 + pad + k.amplitude + v * (sLen - 2 * (pad + k.amplitude));
        }
        const double mid = 0.5 * (k.start + k.end);
        const CableShape shape(k);
        k.intensity = contrasted(shape.toFace(mid, shape.curve(mid)));
        // The padding bounds the slope term loosely; the shape's own bounds decide.
        const Rect2d b = CableShape(k).bounds();
        return b.x >= ext_.x + 0.5 * kMargin && b.y >= ext_.y + 0.5 * kMargin &&
               b.x + b.width <= ext_.x + ext_.width - 0.5 * kMargin &&
               b.y + b.height <= ext_.y + ext_.height - 0.5 * kMargin;
    }

  private:
    const CurvedDistractorParams& p_;
    RNG& rng_;
    FacePainter under_;
    Rect2d ext_;
};

}  // namespace

void Scene::addCurvedDistractors(const CurvedDistractorParams& p) {
    if (faces_.size() != 6) CV_Error(Error::StsBadArg, "Scene::addCurvedDistractors: empty scene");
    validate(p);
    RNG rng(p.seed);
    for (SceneFace& f : faces_) {
        const SceneFace original = f;
        FaceDecorator deco(p, rng, original);
        const double area = f.extent.width * f.extent.height;
        const int count = static_cast<int>(std::floor(p.density * area + rng.uniform(0.0, 1.0)));
        for (int i = 0; i < count; ++i) {
            if (rng.uniform(0.0, 1.0) < p.cableShare) {
                SceneCable k;
                if (deco.cable(f.axis, k)) f.cables.push_back(k);
            } else {
                SceneEllipse e;
                if (deco.ellipse(e)) f.ellipses.push_back(e);
            }
        }
    }
}

}  // namespace omnilines
}  // namespace cv
