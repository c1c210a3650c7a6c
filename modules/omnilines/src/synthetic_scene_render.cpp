// SPDX-License-Identifier: Apache-2.0
// renderSyntheticImage: ray-cast, supersampled rendering of a Scene for any camera model, and
// the ground truth of every visible boundary line.
#include <cmath>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "opencv2/omnilines/synthetic_scene.hpp"
#include "synthetic_scene_internal.hpp"

namespace cv {
namespace omnilines {

using namespace scene_detail;

namespace {

constexpr double kPi = 3.14159265358979323846;

//! Everything one ray needs: camera, field-of-view limits, pose and scene.
struct RayContext {
    const CameraModel* camera;
    const RadialTable* table;
    const Scene* scene;
    Matx33d R;
    Vec3d c;
    Point3d lo, hi;
    bool checkElevation;
    double cosMaxElevation;
    double circleRadius2;  // +inf: no image circle
    Point2d pp;

    //! Is this pixel position inside the model's domain and the field-of-view limits?
    bool rayOfPixel(double u, double v, Vec3d& ray) const {
        const double dx = u - pp.x, dy = v - pp.y;
        if (dx * dx + dy * dy > circleRadius2) return false;
        if (!table->ray(dx, dy, ray)) return false;
        return !checkElevation || ray[2] >= cosMaxElevation * norm(ray);
    }

    //! Grey level seen at (u, v) and the id of its region (kOutsideRegion outside the view).
    float sample(double u, double v, int64_t& region) const {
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
        return static_cast<float>(regionAt(f, face, faceCoordinates(f.axis, c + t * d), region));
    }
};

//! Corner rays of the pixel grid: corner (i, j) is at pixel position (i - 0.5, j - 0.5).
class CornerBody : public ParallelLoopBody {
  public:
    CornerBody(const RayContext& ctx, Mat& value, Mat& region)
        : ctx_(ctx), value_(value), region_(region) {}
    void operator()(const Range& rows) const override {
        for (int j = rows.start; j < rows.end; ++j) {
            float* val = value_.ptr<float>(j);
            int64_t* reg = region_.ptr<int64_t>(j);
            for (int i = 0; i < value_.cols; ++i) val[i] = ctx_.sample(i - 0.5, j - 0.5, reg[i]);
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
                    const bool inside = r0[i] != kOutsideRegion;
                    out[i] = inside ? v0[i] : 0.f;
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

//! One sample of a ground-truth line: the pixel and whether it is visible.
struct TruthSample {
    double theta;
    bool visible;
    Point2d pixel;
};

/** Ground truth of one 3D segment: samples along it, uniform in the angle it subtends at the
    viewpoint and refined until consecutive visible pixels are at most @p step apart. */
class SegmentTracer {
  public:
    SegmentTracer(const RayContext& ctx, Size size, double step)
        : ctx_(ctx), size_(size), step_(step) {}

    bool trace(const SceneSegment& seg, SyntheticSegment& out) {
        const Vec3d P0 = ctx_.R.t() * (Vec3d(seg.p0.x, seg.p0.y, seg.p0.z) - ctx_.c);
        const Vec3d P1 = ctx_.R.t() * (Vec3d(seg.p1.x, seg.p1.y, seg.p1.z) - ctx_.c);
        const Vec3d cross = P0.cross(P1);
        const double n0 = norm(P0), n1 = norm(P1), nc = norm(cross);
        if (!(nc > 1e-12 * n0 * n1)) return false;  // the line passes through the viewpoint
        out.normal = cross / nc;
        out.p0 = seg.p0;
        out.p1 = seg.p1;
        out.p0Camera = Point3d(P0[0], P0[1], P0[2]);
        out.p1Camera = Point3d(P1[0], P1[1], P1[2]);
        out.label = seg.label;
        // In-plane basis: d0 toward P0, e toward P1; the segment is the angle range [0, omega].
        d0_ = P0 / n0;
        e_ = out.normal.cross(d0_);
        q0_ = Vec2d(n0, 0);
        q1_ = Vec2d(P1.dot(d0_), P1.dot(e_));
        const double omega = std::atan2(nc / n0, P1.dot(d0_));

        std::vector<TruthSample> samples;
        const int coarse = std::max(16, static_cast<int>(std::ceil(omega / 0.01)));
        TruthSample prev = at(0.0);
        samples.push_back(prev);
        for (int k = 1; k <= coarse; ++k) {
            const TruthSample next = at(omega * k / coarse);
            refine(prev, next, 0, samples);
            samples.push_back(next);
            prev = next;
        }
        collect(samples, out);
        return out.imageLength > 0;
    }

  private:
    //! The sample at angle theta from P0 in the plane of the segment.
    TruthSample at(double theta) const {
        TruthSample s{theta, false, Point2d()};
        const Vec3d dir = std::cos(theta) * d0_ + std::sin(theta) * e_;
        // Depth of the segment along dir: lambda (cos, sin) = q0 + s (q1 - q0), by Cramer.
        const Vec2d u(std::cos(theta), std::sin(theta)), w = q1_ - q0_;
        const double det = u[0] * (-w[1]) - u[1] * (-w[0]);
        if (std::abs(det) < 1e-300) return s;
        const double lambda = (q0_[0] * (-w[1]) - q0_[1] * (-w[0])) / det;
        if (!ctx_.camera->rayToPixel(dir, s.pixel)) return s;
        Vec3d back;  // the renderer's test: the pixel must back-project (closed domains)
        if (!ctx_.camera->pixelToRay(s.pixel, back)) return s;
        const double u0 = s.pixel.x, v0 = s.pixel.y;
        if (u0 < -0.5 || v0 < -0.5 || u0 > size_.width - 0.5 || v0 > size_.height - 0.5) return s;
        const double dx = u0 - ctx_.pp.x, dy = v0 - ctx_.pp.y;
        if (dx * dx + dy * dy > ctx_.circleRadius2) return s;
        if (ctx_.checkElevation && dir[2] < ctx_.cosMaxElevation) return s;
        // Occlusion: the first surface the ray hits must be the segment itself.
        double t;
        int face;
        if (!exitBox(ctx_.lo, ctx_.hi, ctx_.c, ctx_.R * dir, t, face)) return s;
        s.visible = std::abs(t - lambda) <= 1e-6 * lambda + 1e-9;
        return s;
    }

    void refine(const TruthSample& a, const TruthSample& b, int depth,
                std::vector<TruthSample>& out) const {
        if (depth > 40 || b.theta - a.theta < 1e-12) return;
        if (a.visible && b.visible) {
            if (norm(a.pixel - b.pixel) <= step_) return;
        } else if (a.visible != b.visible) {
            if (b.theta - a.theta < 1e-7) return;  // the end of the visible part, located
        } else {
            return;
        }
        const TruthSample m = at(0.5 * (a.theta + b.theta));
        refine(a, m, depth + 1, out);
        out.push_back(m);
        refine(m, b, depth + 1, out);
    }

    static void collect(const std::vector<TruthSample>& samples, SyntheticSegment& out) {
        std::vector<Point2d> run;
        const auto flush = [&]() {
            if (run.size() >= 2) {
                double len = 0, dev = 0;
                for (size_t i = 1; i < run.size(); ++i) len += norm(run[i] - run[i - 1]);
                const Point2d a = run.front(), chord = run.back() - a;
                const double cl = norm(chord);
                for (const Point2d& p : run) {
                    const Point2d q = p - a;
                    dev = std::max(
                        dev, cl > 1e-12 ? std::abs(chord.x * q.y - chord.y * q.x) / cl : norm(q));
                }
                out.imageLength += len;
                out.chordDeviation = std::max(out.chordDeviation, dev);
                out.imagePolylines.push_back(run);
            }
            run.clear();
        };
        for (const TruthSample& s : samples) {
            if (s.visible)
                run.push_back(s.pixel);
            else
                flush();
        }
        flush();
    }

    const RayContext& ctx_;
    Size size_;
    double step_;
    Vec3d d0_, e_;   // the in-plane basis of the current segment
    Vec2d q0_, q1_;  // its endpoints in that basis
};

//! Traces the ground truth of every boundary segment in parallel.
class TruthBody : public ParallelLoopBody {
  public:
    TruthBody(const RayContext& ctx, Size size, double step,
              const std::vector<SceneSegment>& segments, std::vector<SyntheticSegment>& out,
              std::vector<uchar>& keep)
        : ctx_(ctx), size_(size), step_(step), segments_(segments), out_(out), keep_(keep) {}
    void operator()(const Range& range) const override {
        SegmentTracer tracer(ctx_, size_, step_);
        for (int i = range.start; i < range.end; ++i)
            keep_[i] = tracer.trace(segments_[i], out_[i]) ? 1 : 0;
    }

  private:
    const RayContext& ctx_;
    Size size_;
    double step_;
    const std::vector<SceneSegment>& segments_;
    std::vector<SyntheticSegment>& out_;
    std::vector<uchar>& keep_;
};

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
    out.camera = camera;
    out.imageSize = size;
    out.pose = pose;
    out.params = p;

    const std::vector<SceneSegment> segments = scene.boundarySegments();
    std::vector<SyntheticSegment> traced(segments.size());
    std::vector<uchar> keep(segments.size(), 0);
    parallel_for_(Range(0, static_cast<int>(segments.size())),
                  TruthBody(ctx, size, p.truthStepPixels, segments, traced, keep));
    for (size_t i = 0; i < traced.size(); ++i)
        if (keep[i]) out.lines.push_back(std::move(traced[i]));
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
