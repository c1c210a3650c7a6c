// SPDX-License-Identifier: Apache-2.0
// Ground truth of a render: the visible image of every straight boundary line of the scene, and
// of every curved boundary that is not a line (distractor outlines, the optics' circles).
#include <cmath>
#include <functional>
#include <opencv2/core/utility.hpp>

#include "simulation/synthetic_scene_raycast.hpp"

namespace cv {
namespace omnilines {
namespace scene_detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

//! One sample of a ground-truth curve: its parameter, the pixel and whether it is visible.
struct TruthSample {
    double theta;
    bool visible;
    Point2d pixel;
};

/** Samples of a curve parameterised by theta in [t0, t1]: @p coarse uniform steps, refined by
    bisection until consecutive visible pixels are at most @p step apart and the ends of the
    visible parts are located to 1e-7 in theta. @p at gives the sample at theta. */
template <class At>
class CurveSampler {
  public:
    CurveSampler(const At& at, double step) : at_(at), step_(step) {}

    std::vector<TruthSample> sample(double t0, double t1, int coarse) const {
        std::vector<TruthSample> samples;
        TruthSample prev = at_(t0);
        samples.push_back(prev);
        for (int k = 1; k <= coarse; ++k) {
            const TruthSample next = at_(t0 + (t1 - t0) * k / coarse);
            refine(prev, next, 0, samples);
            samples.push_back(next);
            prev = next;
        }
        return samples;
    }

  private:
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
        const TruthSample m = at_(0.5 * (a.theta + b.theta));
        refine(a, m, depth + 1, out);
        out.push_back(m);
        refine(m, b, depth + 1, out);
    }

    const At& at_;
    double step_;
};

/** The visible runs of @p samples as polylines (appended), their total length added to
    @p length and the largest distance of a run from its chord kept in @p deviation. */
void collectRuns(const std::vector<TruthSample>& samples,
                 std::vector<std::vector<Point2d> >& polylines, double& length, double& deviation) {
    std::vector<Point2d> run;
    const auto flush = [&]() {
        if (run.size() >= 2) {
            double len = 0, dev = 0;
            for (size_t i = 1; i < run.size(); ++i) len += norm(run[i] - run[i - 1]);
            const Point2d a = run.front(), chord = run.back() - a;
            const double cl = norm(chord);
            for (const Point2d& p : run) {
                const Point2d q = p - a;
                dev = std::max(dev,
                               cl > 1e-12 ? std::abs(chord.x * q.y - chord.y * q.x) / cl : norm(q));
            }
            length += len;
            deviation = std::max(deviation, dev);
            polylines.push_back(run);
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

/** Ground truth of one 3D segment: samples along it, uniform in the angle it subtends at the
    viewpoint; a sample is visible when imaged and the first surface its ray hits is the segment
    itself. */
class SegmentTracer {
  public:
    SegmentTracer(const RayContext& ctx, double step) : ctx_(ctx), step_(step) {}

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

        const auto at = [this](double theta) { return this->at(theta); };
        const CurveSampler<decltype(at)> sampler(at, step_);
        const int coarse = std::max(16, static_cast<int>(std::ceil(omega / 0.01)));
        collectRuns(sampler.sample(0.0, omega, coarse), out.imagePolylines, out.imageLength,
                    out.chordDeviation);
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
        if (!ctx_.imagedAt(dir, s.pixel)) return s;
        // Occlusion: the first surface the ray hits must be the segment itself.
        double t;
        int face;
        if (!exitBox(ctx_.lo, ctx_.hi, ctx_.c, ctx_.R * dir, t, face)) return s;
        s.visible = std::abs(t - lambda) <= 1e-6 * lambda + 1e-9;
        return s;
    }

    const RayContext& ctx_;
    double step_;
    Vec3d d0_, e_;   // the in-plane basis of the current segment
    Vec2d q0_, q1_;  // its endpoints in that basis
};

//! A curve on a face: its point and a direction across it at parameter t (face coordinates).
typedef std::function<Point2d(double, Point2d&)> FaceCurve;

/** Ground truth of the outline of a painted distractor: a sample is visible when imaged, on the
    face the ray hits first, and a boundary there (the grey levels on its two sides differ: an
    outline painted over by a later shape is not). */
class OutlineTracer {
  public:
    OutlineTracer(const RayContext& ctx, int face, double step)
        : ctx_(ctx), face_(face), step_(step) {
        const Vec3d diag(ctx.hi - ctx.lo);
        eps_ = 1e-6 * norm(diag);
    }

    void trace(const FaceCurve& curve, double t0, double t1, int coarse,
               SyntheticDistractor& out) const {
        const auto at = [&](double t) { return this->at(curve, t); };
        const CurveSampler<decltype(at)> sampler(at, step_);
        double deviation = 0;
        collectRuns(sampler.sample(t0, t1, coarse), out.imagePolylines, out.imageLength, deviation);
    }

  private:
    TruthSample at(const FaceCurve& curve, double t) const {
        TruthSample s{t, false, Point2d()};
        Point2d across;
        const Point2d ab = curve(t, across);
        const SceneFace& f = ctx_.scene->faces()[face_];
        const Point3d X = worldPoint(f.axis, f.offset, ab);
        Vec3d dir = ctx_.R.t() * (Vec3d(X.x, X.y, X.z) - ctx_.c);
        const double depth = norm(dir);
        if (!(depth > 0)) return s;
        dir /= depth;
        if (!ctx_.imagedAt(dir, s.pixel)) return s;
        double t_;
        int face;
        if (!exitBox(ctx_.lo, ctx_.hi, ctx_.c, ctx_.R * dir, t_, face) || face != face_) return s;
        const FacePainter& painter = (*ctx_.painters)[face_];
        s.visible = std::abs(painter.intensityAt(ab + eps_ * across) -
                             painter.intensityAt(ab - eps_ * across)) > 1e-6;
        return s;
    }

    const RayContext& ctx_;
    int face_;
    double step_, eps_;
};

//! Traces the outline of distractor @p job (face, shape) of the scene.
struct OutlineJob {
    int face;
    bool cable;
    int index;
};

void traceOutline(const RayContext& ctx, double step, const OutlineJob& job,
                  SyntheticDistractor& out) {
    const FacePainter& painter = (*ctx.painters)[job.face];
    const OutlineTracer tracer(ctx, job.face, step);
    out.face = job.face;
    out.index = job.index;
    if (!job.cable) {
        const EllipseShape& e = painter.ellipses()[job.index];
        out.label = e.ellipse().label;
        tracer.trace([&](double t, Point2d& n) { return e.outline(t, n); }, 0, 2 * kPi, 64, out);
        return;
    }
    const CableShape& c = painter.cables()[job.index];
    const SceneCable& sc = c.cable();
    out.label = sc.label;
    const int coarse = std::max(64, static_cast<int>(std::ceil((sc.end - sc.start) / 0.05)));
    for (int sign : {-1, 1}) {
        // The band's edge s = curve(t) +- thickness(t); across it: the centre line's normal.
        tracer.trace(
            [&](double t, Point2d& n) {
                const double d = c.slope(t), l = std::sqrt(1 + d * d);
                n = c.toFace(-d / l, 1 / l);
                return c.toFace(t, c.curve(t) + sign * c.thickness(t));
            },
            sc.start, sc.end, coarse, out);
    }
    for (double e : {sc.start, sc.end}) {
        // The round caps (their parts inside the band are no boundary and drop out).
        const Point2d centre = c.toFace(e, c.curve(e));
        tracer.trace(
            [&](double t, Point2d& n) {
                n = Point2d(std::cos(t), std::sin(t));
                return centre + sc.halfWidth * n;
            },
            0, 2 * kPi, 32, out);
    }
}

//! The visible pieces of the circle of radius @p radius about the principal point.
void traceCircle(const RayContext& ctx, double radius, double step, SyntheticDistractor& out) {
    const int n = std::max(64, static_cast<int>(std::ceil(2 * kPi * radius / step)));
    std::vector<TruthSample> samples;
    for (int k = 0; k <= n; ++k) {
        const double t = 2 * kPi * k / n;
        const Point2d p = ctx.pp + radius * Point2d(std::cos(t), std::sin(t));
        const bool inside = p.x >= -0.5 && p.y >= -0.5 && p.x <= ctx.size.width - 0.5 &&
                            p.y <= ctx.size.height - 0.5;
        samples.push_back({t, inside, p});
    }
    double deviation = 0;
    collectRuns(samples, out.imagePolylines, out.imageLength, deviation);
}

class LineBody : public ParallelLoopBody {
  public:
    LineBody(const RayContext& ctx, double step, const std::vector<SceneSegment>& segments,
             std::vector<SyntheticSegment>& out, std::vector<uchar>& keep)
        : ctx_(ctx), step_(step), segments_(segments), out_(out), keep_(keep) {}
    void operator()(const Range& range) const override {
        SegmentTracer tracer(ctx_, step_);
        for (int i = range.start; i < range.end; ++i)
            keep_[i] = tracer.trace(segments_[i], out_[i]) ? 1 : 0;
    }

  private:
    const RayContext& ctx_;
    double step_;
    const std::vector<SceneSegment>& segments_;
    std::vector<SyntheticSegment>& out_;
    std::vector<uchar>& keep_;
};

class OutlineBody : public ParallelLoopBody {
  public:
    OutlineBody(const RayContext& ctx, double step, const std::vector<OutlineJob>& jobs,
                std::vector<SyntheticDistractor>& out)
        : ctx_(ctx), step_(step), jobs_(jobs), out_(out) {}
    void operator()(const Range& range) const override {
        for (int i = range.start; i < range.end; ++i) traceOutline(ctx_, step_, jobs_[i], out_[i]);
    }

  private:
    const RayContext& ctx_;
    double step_;
    const std::vector<OutlineJob>& jobs_;
    std::vector<SyntheticDistractor>& out_;
};

}  // namespace

void traceTruth(const RayContext& ctx, double step, std::vector<SyntheticSegment>& lines,
                std::vector<SyntheticDistractor>& distractors) {
    const std::vector<SceneSegment> segments = ctx.scene->boundarySegments();
    std::vector<SyntheticSegment> traced(segments.size());
    std::vector<uchar> keep(segments.size(), 0);
    parallel_for_(Range(0, static_cast<int>(segments.size())),
                  LineBody(ctx, step, segments, traced, keep));
    for (size_t i = 0; i < traced.size(); ++i)
        if (keep[i]) lines.push_back(std::move(traced[i]));

    std::vector<OutlineJob> jobs;
    for (int f = 0; f < static_cast<int>(ctx.painters->size()); ++f) {
        const FacePainter& p = (*ctx.painters)[f];
        for (int i = 0; i < static_cast<int>(p.ellipses().size()); ++i)
            jobs.push_back({f, false, i});
        for (int i = 0; i < static_cast<int>(p.cables().size()); ++i) jobs.push_back({f, true, i});
    }
    std::vector<SyntheticDistractor> outlines(jobs.size());
    parallel_for_(Range(0, static_cast<int>(jobs.size())), OutlineBody(ctx, step, jobs, outlines));
    for (SyntheticDistractor& d : outlines)
        if (d.imageLength > 0) distractors.push_back(std::move(d));

    std::vector<OpticsOverlay::Edge> circles = ctx.optics.edges();
    if (std::isfinite(ctx.fovRadius)) circles.push_back({"fov", ctx.fovRadius});
    for (const OpticsOverlay::Edge& e : circles) {
        if (!(e.radius > 0)) continue;
        SyntheticDistractor d;
        d.label = e.label;
        d.radius = e.radius;
        traceCircle(ctx, e.radius, step, d);
        if (d.imageLength > 0) distractors.push_back(std::move(d));
    }
}

}  // namespace scene_detail
}  // namespace omnilines
}  // namespace cv
