// SPDX-License-Identifier: Apache-2.0
// What the renderer and the ground-truth tracer share: the rays of pixels through the camera,
// the scene they hit, the field-of-view limits and the optics overlaid about the principal
// point (rim band, camera reflection).
#ifndef OMNILINES_SRC_SYNTHETIC_SCENE_RAYCAST_HPP
#define OMNILINES_SRC_SYNTHETIC_SCENE_RAYCAST_HPP

#include <cmath>
#include <vector>

#include "opencv2/omnilines/synthetic_scene.hpp"
#include "simulation/synthetic_scene_internal.hpp"
#include "simulation/synthetic_scene_painter.hpp"

namespace cv {
namespace omnilines {
namespace scene_detail {

/** The rim band and the camera reflection of RenderParams as a radial profile about the
    principal point: a pixel is scene (1 - w) + level w, with w and level functions of the radius.
 */
class OpticsOverlay {
  public:
    OpticsOverlay() {}
    //! @p fovRadius from renderFieldOfViewRadius(); throws if the rim band needs it and it is
    //! infinite.
    OpticsOverlay(const CameraModel& camera, const RenderParams& p, double fovRadius);

    bool active() const { return rim_ || reflection_; }
    //! The overlay at radius r applied to a scene grey level.
    double apply(double scene, double r) const;
    //! Total weight of the overlay at radius r (0: the scene shows, 1: hidden).
    double weight(double r) const;
    /** The scene is hidden at radius r (the ground truth's rule): weight >= kHiddenWeight, less
        than a tenth of its contrast left. Where more shows, a detector may follow an edge. */
    bool hides(double r) const { return active() && weight(r) >= kHiddenWeight; }
    static constexpr double kHiddenWeight = 0.9;

    //! The circles of the ground truth: label and radius (see SyntheticDistractor::label).
    struct Edge {
        const char* label;
        double radius;
    };
    std::vector<Edge> edges() const;

    //! Half-width of the blurred edge of the reflection disc, pixels.
    static constexpr double kDiscEdge = 1.0;

  private:
    double rimWeight(double r) const;
    double reflectionWeight(double r, double& level) const;

    bool rim_ = false, reflection_ = false;
    double rimInner_ = 0, rimFull_ = 0, rimOuter_ = 0, rimLevel_ = 0;
    double disc_ = 0, haloFade_ = 0, haloOuter_ = 0, discLevel_ = 0, haloLevel_ = 0;
    bool halo_ = false;
};

//! Everything one ray needs: camera, field-of-view limits, pose, scene and optics.
struct RayContext {
    const CameraModel* camera;
    const RadialTable* table;
    const Scene* scene;
    const std::vector<FacePainter>* painters;  // indexed, one per face
    Matx33d R;
    Vec3d c;
    Point3d lo, hi;
    bool checkElevation;
    double cosMaxElevation;
    double circleRadius2;  // +inf: no image circle
    Point2d pp;
    OpticsOverlay optics;
    double fovRadius;  // renderFieldOfViewRadius(), +inf when unbounded
    Size size;

    //! Is this pixel position inside the model's domain and the field-of-view limits?
    bool rayOfPixel(double u, double v, Vec3d& ray) const {
        const double dx = u - pp.x, dy = v - pp.y;
        if (dx * dx + dy * dy > circleRadius2) return false;
        if (!table->ray(dx, dy, ray)) return false;
        return !checkElevation || ray[2] >= cosMaxElevation * norm(ray);
    }

    //! Scene grey level seen at (u, v), without the optics, and the id of its region
    //! (kOutsideRegion outside the view).
    float sceneSample(double u, double v, int64_t& region) const {
        Vec3d ray;
        if (!rayOfPixel(u, v, ray)) {
            region = kOutsideRegion;
            return 0.f;
        }
        const Vec3d d = R * ray;
        double t;
        int face;
        exitBox(lo, hi, c, d, t, face);
        const SceneFace& f = scene->faces()[face];
        return static_cast<float>(
            (*painters)[face].regionAt(face, faceCoordinates(f.axis, c + t * d), region));
    }

    //! Grey level at (u, v) with the optics.
    float sample(double u, double v, int64_t& region) const {
        const float g = sceneSample(u, v, region);
        if (!optics.active() || region == kOutsideRegion) return g;
        const double dx = u - pp.x, dy = v - pp.y;
        return static_cast<float>(optics.apply(g, std::sqrt(dx * dx + dy * dy)));
    }

    /** Pixel of the unit camera-frame direction @p dir when it is imaged: inside the model's
        domain (the pixel back-projects), the image ([-0.5, W - 0.5] x [-0.5, H - 0.5]), the
        image circle and the elevation limit, and not hidden by the optics. Occlusion is the
        caller's. */
    bool imagedAt(const Vec3d& dir, Point2d& pixel) const {
        if (!camera->rayToPixel(dir, pixel)) return false;
        Vec3d back;  // the renderer's test: the pixel must back-project (closed domains)
        if (!camera->pixelToRay(pixel, back)) return false;
        const double u0 = pixel.x, v0 = pixel.y;
        if (u0 < -0.5 || v0 < -0.5 || u0 > size.width - 0.5 || v0 > size.height - 0.5) return false;
        const double dx = u0 - pp.x, dy = v0 - pp.y;
        if (dx * dx + dy * dy > circleRadius2) return false;
        if (checkElevation && dir[2] < cosMaxElevation) return false;
        return !optics.hides(std::sqrt(dx * dx + dy * dy));
    }
};

/** Traces the ground truth of a render: every visible boundary line of the scene (its plane
    normal, image length and polylines) and every visible curved non-line (distractor outlines,
    optics edges), in parallel. */
void traceTruth(const RayContext& ctx, double step, std::vector<SyntheticSegment>& lines,
                std::vector<SyntheticDistractor>& distractors);

}  // namespace scene_detail
}  // namespace omnilines
}  // namespace cv

#endif
