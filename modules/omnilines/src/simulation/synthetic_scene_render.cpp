// SPDX-License-Identifier: Apache-2.0
// renderSyntheticImage: ray-cast, supersampled rendering of a Scene for any camera model, with
// the optics about the principal point, blur and noise; the ground truth is traced by
// synthetic_scene_trace.cpp.
#include <cmath>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "opencv2/omnilines/synthetic_scene.hpp"
#include "simulation/synthetic_scene_raycast.hpp"

namespace cv {
namespace omnilines {

using namespace scene_detail;

namespace {

constexpr double kPi = 3.14159265358979323846;

//! Corner rays of the pixel grid: corner (i, j) is at pixel position (i - 0.5, j - 0.5).
class CornerBody : public ParallelLoopBody {
  public:
    CornerBody(const RayContext& ctx, Mat& value, Mat& region)
        : ctx_(ctx), value_(value), region_(region) {}
    void operator()(const Range& rows) const override {
        for (int j = rows.start; j < rows.end; ++j) {
            float* val = value_.ptr<float>(j);
            int64_t* reg = region_.ptr<int64_t>(j);
            for (int i = 0; i < value_.cols; ++i)
                val[i] = ctx_.sceneSample(i - 0.5, j - 0.5, reg[i]);
        }
    }

  private:
    const RayContext& ctx_;
    Mat& value_;
    Mat& region_;
};

//! One row of pixels: uniform pixels from the corners, the others supersampled K x K.
class PixelBody : public ParallelLoopBody {
  public:
    PixelBody(const RayContext& ctx, int K, bool adaptive, const Mat& cornerValue,
              const Mat& cornerRegion, Mat& image, Mat& coverage)
        : ctx_(ctx),
          K_(K),
          adaptive_(adaptive),
          cornerValue_(cornerValue),
          cornerRegion_(cornerRegion),
          image_(image),
          coverage_(coverage) {}

    void operator()(const Range& rows) const override {
        const double step = 1.0 / K_;
        for (int j = rows.start; j < rows.end; ++j) {
            float* out = image_.ptr<float>(j);
            uchar* cov = coverage_.ptr<uchar>(j);
            const int64_t* r0 = adaptive_ ? cornerRegion_.ptr<int64_t>(j) : nullptr;
            const int64_t* r1 = adaptive_ ? cornerRegion_.ptr<int64_t>(j + 1) : nullptr;
            const float* v0 = adaptive_ ? cornerValue_.ptr<float>(j) : nullptr;
            for (int i = 0; i < image_.cols; ++i) {
                if (adaptive_ && r0[i] == r0[i + 1] && r0[i] == r1[i] && r0[i] == r1[i + 1]) {
                    // A uniform scene region; the optics (smooth radial ramps) at the centre.
                    const bool inside = r0[i] != kOutsideRegion;
                    out[i] = !inside ? 0.f
                             : ctx_.optics.active()
                                 ? static_cast<float>(ctx_.optics.apply(
                                       v0[i], std::hypot(i - ctx_.pp.x, j - ctx_.pp.y)))
                                 : v0[i];
                    cov[i] = inside ? 255 : 0;
                    continue;
                }
                double sum = 0;
                int inside = 0;
                for (int sy = 0; sy < K_; ++sy) {
                    const double v = j - 0.5 + (sy + 0.5) * step;
                    for (int sx = 0; sx < K_; ++sx) {
                        int64_t region;
                        sum += ctx_.sample(i - 0.5 + (sx + 0.5) * step, v, region);
                        inside += region != kOutsideRegion;
                    }
                }
                out[i] = static_cast<float>(sum / (K_ * K_));
                cov[i] = inside ? 255 : 0;
            }
        }
    }

  private:
    const RayContext& ctx_;
    int K_;
    bool adaptive_;
    const Mat& cornerValue_;
    const Mat& cornerRegion_;
    Mat& image_;
    Mat& coverage_;
};

void checkParams(Size size, const Scene& scene, const CameraPose& pose, const RenderParams& p) {
    if (size.width < 1 || size.height < 1 || size.width > 32768 || size.height > 32768)
        CV_Error(Error::StsBadArg, "renderSyntheticImage: the image size must be 1..32768 pixels");
    if (p.supersampling < 1 || p.supersampling > 16)
        CV_Error_(Error::StsBadArg,
                  ("renderSyntheticImage: supersampling must be 1..16 (got %d)", p.supersampling));
    if (!(std::isfinite(p.maxElevationDegrees) && p.maxElevationDegrees >= 0 &&
          p.maxElevationDegrees <= 180))
        CV_Error(Error::StsBadArg, "renderSyntheticImage: maxElevationDegrees must be in [0, 180]");
    if (!(std::isfinite(p.imageCircleRadius) && p.imageCircleRadius >= 0))
        CV_Error(Error::StsBadArg, "renderSyntheticImage: imageCircleRadius must be >= 0");
    if (!(std::isfinite(p.noiseSigma) && p.noiseSigma >= 0))
        CV_Error(Error::StsBadArg, "renderSyntheticImage: noiseSigma must be finite and >= 0");
    if (!(std::isfinite(p.blurSigma) && p.blurSigma >= 0 && p.blurSigma <= 50))
        CV_Error(Error::StsBadArg, "renderSyntheticImage: blurSigma must be in [0, 50]");
    if (!(std::isfinite(p.truthStepPixels) && p.truthStepPixels >= 0.01 &&
          p.truthStepPixels <= 100))
        CV_Error(Error::StsBadArg, "renderSyntheticImage: truthStepPixels must be in [0.01, 100]");
    const auto grey = [](double g) { return std::isfinite(g) && g >= 0 && g <= 255; };
    if (!(std::isfinite(p.rimBandWidth) && p.rimBandWidth > 0 && p.rimBandWidth <= 1))
        CV_Error(Error::StsBadArg, "renderSyntheticImage: rimBandWidth must be in (0, 1]");
    if (!(std::isfinite(p.rimBandSoftness) && p.rimBandSoftness >= 0 && p.rimBandSoftness <= 1))
        CV_Error(Error::StsBadArg, "renderSyntheticImage: rimBandSoftness must be in [0, 1]");
    if (!(std::isfinite(p.reflectionRadius) && p.reflectionRadius > 0 && p.reflectionRadius <= 10))
        CV_Error(Error::StsBadArg, "renderSyntheticImage: reflectionRadius must be in (0, 10]");
    if (!(std::isfinite(p.haloWidth) && p.haloWidth >= 0 && p.haloWidth <= 10))
        CV_Error(Error::StsBadArg, "renderSyntheticImage: haloWidth must be in [0, 10]");
    if (!grey(p.rimBandIntensity) || !grey(p.reflectionIntensity) || !grey(p.haloIntensity))
        CV_Error(Error::StsBadArg,
                 "renderSyntheticImage: the rim band, reflection and halo intensities must be in "
                 "[0, 255]");
    if (scene.faces().size() != 6)
        CV_Error(Error::StsBadArg, "renderSyntheticImage: the scene is empty");
    const Matx33d RtR = pose.rotation.t() * pose.rotation;
    if (!(norm(RtR - Matx33d::eye()) < 1e-6 && determinant(pose.rotation) > 0))
        CV_Error(Error::StsBadArg, "renderSyntheticImage: the pose rotation is not a rotation");
    const Vec3d& c = pose.position;
    if (!scene.contains(Point3d(c[0], c[1], c[2])))
        CV_Error(Error::StsBadArg,
                 "renderSyntheticImage: the viewpoint must be strictly inside the scene box");
}

}  // namespace

SyntheticImage renderSyntheticImage(const CameraModel& camera, Size size, const Scene& scene,
                                    const CameraPose& pose, const RenderParams& p) {
    checkParams(size, scene, pose, p);
    RayContext ctx;
    ctx.camera = &camera;
    ctx.scene = &scene;
    ctx.R = pose.rotation;
    ctx.c = pose.position;
    ctx.lo = scene.boxMin();
    ctx.hi = scene.boxMax();
    ctx.checkElevation = p.maxElevationDegrees > 0;
    ctx.cosMaxElevation = std::cos(p.maxElevationDegrees * kPi / 180);
    ctx.circleRadius2 = p.imageCircleRadius > 0 ? p.imageCircleRadius * p.imageCircleRadius
                                                : std::numeric_limits<double>::infinity();
    ctx.pp = camera.principalPoint();
    ctx.size = size;
    ctx.fovRadius = renderFieldOfViewRadius(camera, p);
    ctx.optics = OpticsOverlay(camera, p, ctx.fovRadius);
    std::vector<FacePainter> painters;
    for (const SceneFace& f : scene.faces()) painters.emplace_back(f, true);
    ctx.painters = &painters;
    // The largest radius of the image: its farthest corner from the principal point.
    double maxRadius = 0;
    for (int corner = 0; corner < 4; ++corner) {
        const double u = corner & 1 ? size.width + 0.5 : -0.5;
        const double v = corner & 2 ? size.height + 0.5 : -0.5;
        maxRadius = std::max(maxRadius, std::hypot(u - ctx.pp.x, v - ctx.pp.y));
    }
    if (p.imageCircleRadius > 0) maxRadius = std::min(maxRadius, p.imageCircleRadius);
    const RadialTable table(camera, maxRadius);
    ctx.table = &table;

    const int K = p.supersampling;
    const bool adaptive = p.adaptive && K > 1;
    Mat cornerValue, cornerRegion;
    if (adaptive) {
        cornerValue.create(size.height + 1, size.width + 1, CV_32F);
        cornerRegion.create(size.height + 1, size.width + 1, CV_64F);  // holds int64 ids
        parallel_for_(Range(0, size.height + 1), CornerBody(ctx, cornerValue, cornerRegion));
    }
    Mat image(size, CV_32F), coverage(size, CV_8U);
    parallel_for_(Range(0, size.height),
                  PixelBody(ctx, K, adaptive, cornerValue, cornerRegion, image, coverage));

    if (p.blurSigma > 0) GaussianBlur(image, image, Size(0, 0), p.blurSigma);
    if (p.noiseSigma > 0) {
        Mat noise(size, CV_32F);
        RNG rng(p.noiseSeed ? p.noiseSeed : 1);
        rng.fill(noise, RNG::NORMAL, 0.0, p.noiseSigma);
        add(image, noise, image, coverage);
    }

    SyntheticImage out;
    image.convertTo(out.image, CV_8U);
    out.image.setTo(0, coverage == 0);
    out.fieldOfViewMask = coverage;
    out.sceneMask = coverage.clone();
    if (ctx.optics.active())
        for (int j = 0; j < size.height; ++j) {
            uchar* m = out.sceneMask.ptr<uchar>(j);
            for (int i = 0; i < size.width; ++i)
                if (ctx.optics.hides(std::hypot(i - ctx.pp.x, j - ctx.pp.y))) m[i] = 0;
        }
    out.camera = camera;
    out.imageSize = size;
    out.pose = pose;
    out.params = p;
    traceTruth(ctx, p.truthStepPixels, out.lines, out.distractors);
    return out;
}

double rvlForImage(Size imageSize, double fractionOfHalfDiagonal) {
    if (imageSize.width < 1 || imageSize.height < 1)
        CV_Error(Error::StsBadArg, "rvlForImage: the image size must be positive");
    if (!(std::isfinite(fractionOfHalfDiagonal) && fractionOfHalfDiagonal > 0))
        CV_Error(Error::StsBadArg, "rvlForImage: the fraction must be finite and > 0");
    return fractionOfHalfDiagonal * 0.5 * std::hypot(imageSize.width, imageSize.height);
}

}  // namespace omnilines
}  // namespace cv
