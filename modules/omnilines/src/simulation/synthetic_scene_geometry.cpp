// SPDX-License-Identifier: Apache-2.0
// Scene: the closed, painted box of the synthetic images, its ray caster and its 3D boundary
// lines (the ground truth of renderSyntheticImage).
#include <algorithm>
#include <cmath>

#include "opencv2/omnilines/synthetic_scene.hpp"
#include "simulation/synthetic_scene_internal.hpp"
#include "simulation/synthetic_scene_painter.hpp"

namespace cv {
namespace omnilines {

using namespace scene_detail;

double SceneFace::intensityAt(Point2d ab) const {
    return FacePainter(*this, false).intensityAt(ab);
}

Scene Scene::box(Point3d boxMin, Point3d boxMax, const std::vector<double>& faceIntensities) {
    const double v[6] = {boxMin.x, boxMin.y, boxMin.z, boxMax.x, boxMax.y, boxMax.z};
    for (double x : v)
        if (!std::isfinite(x)) CV_Error(Error::StsBadArg, "Scene::box: the corners must be finite");
    if (!(boxMax.x > boxMin.x && boxMax.y > boxMin.y && boxMax.z > boxMin.z))
        CV_Error(Error::StsBadArg, "Scene::box: boxMax must exceed boxMin on every axis");
    if (faceIntensities.size() != 6)
        CV_Error(Error::StsBadArg, "Scene::box: give six face intensities");
    static const char* const labels[6] = {"x_min_wall", "x_max_wall", "y_min_wall",
                                          "y_max_wall", "floor",      "ceiling"};
    Scene s;
    s.boxMin_ = boxMin;
    s.boxMax_ = boxMax;
    for (int i = 0; i < 6; ++i) {
        if (!std::isfinite(faceIntensities[i]))
            CV_Error(Error::StsBadArg, "Scene::box: face intensities must be finite");
        SceneFace f;
        f.axis = i / 2;
        f.offset = component(i % 2 ? boxMax : boxMin, f.axis);
        int ia, ib;
        faceAxes(f.axis, ia, ib);
        f.extent = Rect2d(component(boxMin, ia), component(boxMin, ib),
                          component(boxMax, ia) - component(boxMin, ia),
                          component(boxMax, ib) - component(boxMin, ib));
        f.intensity = f.tileIntensity = faceIntensities[i];
        f.label = labels[i];
        s.faces_.push_back(f);
    }
    return s;
}

bool Scene::contains(Point3d p, double margin) const {
    return faces_.size() == 6 && p.x > boxMin_.x + margin && p.x < boxMax_.x - margin &&
           p.y > boxMin_.y + margin && p.y < boxMax_.y - margin && p.z > boxMin_.z + margin &&
           p.z < boxMax_.z - margin;
}

bool Scene::castRay(Point3d origin, Vec3d dir, double& t, int& face, double& intensity) const {
    if (!contains(origin)) return false;
    const Vec3d o(origin.x, origin.y, origin.z);
    if (!exitBox(boxMin_, boxMax_, o, dir, t, face)) return false;
    intensity = FacePainter(faces_[face], false)
                    .intensityAt(faceCoordinates(faces_[face].axis, o + t * dir));
    return true;
}

namespace {

//! A candidate boundary coordinate of a face and the label of what put it there.
struct Candidate {
    double value;
    std::string label;
};

//! Sorted candidates strictly inside (lo, hi), duplicates (within tol) merged, first label kept.
std::vector<Candidate> interior(std::vector<Candidate> c, double lo, double hi, double tol) {
    std::stable_sort(c.begin(), c.end(),
                     [](const Candidate& x, const Candidate& y) { return x.value < y.value; });
    std::vector<Candidate> out;
    for (const Candidate& k : c) {
        if (!(k.value > lo + tol && k.value < hi - tol)) continue;
        if (!out.empty() && k.value - out.back().value < tol) continue;
        out.push_back(k);
    }
    return out;
}

//! Lines of constant a (which = 0) or constant b (which = 1) a face can have boundaries on.
std::vector<Candidate> faceCandidates(const SceneFace& f, int which, double tol) {
    std::vector<Candidate> c;
    for (const ScenePatch& p : f.patches) {
        const double lo = which == 0 ? p.area.x : p.area.y;
        const double len = which == 0 ? p.area.width : p.area.height;
        c.push_back({lo, p.label});
        c.push_back({lo + len, p.label});
    }
    const double lo = which == 0 ? f.extent.x : f.extent.y;
    const double hi = lo + (which == 0 ? f.extent.width : f.extent.height);
    const double cell = which == 0 ? f.tileSize.width : f.tileSize.height;
    const double origin = which == 0 ? f.tileOrigin.x : f.tileOrigin.y;
    if (f.tileSize.width > 0 && f.tileSize.height > 0 && cell > 0) {
        const double first = origin + std::ceil((lo - origin) / cell) * cell;
        for (double v = first; v < hi; v += cell) c.push_back({v, "tile"});
    }
    return interior(c, lo, hi, tol);
}

/** Splits the line [s0, s1] at @p cuts, keeps the pieces where @p differs(mid) holds and merges
    neighbours; appends [start, end] intervals to @p out. */
template <class Differs>
void boundaryIntervals(double s0, double s1, const std::vector<double>& cuts,
                       const Differs& differs, std::vector<std::pair<double, double> >& out) {
    std::vector<double> knots{s0};
    for (double c : cuts)
        if (c > s0 && c < s1) knots.push_back(c);
    knots.push_back(s1);
    std::sort(knots.begin(), knots.end());
    bool open = false;
    double start = s0;
    for (size_t i = 0; i + 1 < knots.size(); ++i) {
        const bool d = differs(0.5 * (knots[i] + knots[i + 1]));
        if (d && !open) {
            start = knots[i];
            open = true;
        } else if (!d && open) {
            out.push_back({start, knots[i]});
            open = false;
        }
    }
    if (open) out.push_back({start, s1});
}

std::vector<double> values(const std::vector<Candidate>& c) {
    std::vector<double> v;
    for (const Candidate& k : c) v.push_back(k.value);
    return v;
}

}  // namespace

std::vector<SceneSegment> Scene::boundarySegments() const {
    std::vector<SceneSegment> out;
    if (faces_.size() != 6) return out;
    const double size = norm(Vec3d(boxMax_ - boxMin_));
    const double tol = 1e-9 * size, eps = 1e-6 * size;
    const double minDiff = 1e-6;  // grey levels

    // Lines inside each face: patch and tile edges, cut where they enter or leave a distractor.
    std::vector<FacePainter> painters;
    for (const SceneFace& f : faces_) painters.emplace_back(f, false);
    std::vector<std::vector<Candidate> > cand[2];
    for (const SceneFace& f : faces_)
        for (int w = 0; w < 2; ++w) cand[w].push_back(faceCandidates(f, w, tol));
    for (int fi = 0; fi < 6; ++fi) {
        const SceneFace& f = faces_[fi];
        for (int w = 0; w < 2; ++w) {
            // A line of constant coordinate w runs along the other coordinate.
            const double s0 = w == 0 ? f.extent.y : f.extent.x;
            const double s1 = s0 + (w == 0 ? f.extent.height : f.extent.width);
            const std::vector<double> faceCuts = values(cand[1 - w][fi]);
            const FacePainter& painter = painters[fi];
            for (const Candidate& c : cand[w][fi]) {
                const auto at = [&](double across, double along) {
                    return w == 0 ? Point2d(across, along) : Point2d(along, across);
                };
                const auto differs = [&](double s) {
                    return std::abs(painter.intensityAt(at(c.value - eps, s)) -
                                    painter.intensityAt(at(c.value + eps, s))) > minDiff;
                };
                std::vector<double> cuts = faceCuts;
                painter.distractorCrossings(w, c.value, s0, s1, cuts);
                std::vector<std::pair<double, double> > pieces;
                boundaryIntervals(s0, s1, cuts, differs, pieces);
                for (const auto& p : pieces)
                    out.push_back({worldPoint(f.axis, f.offset, at(c.value, p.first)),
                                   worldPoint(f.axis, f.offset, at(c.value, p.second)), c.label});
            }
        }
    }

    // The twelve box edges, between faces normal to axes k1 < k2, running along axis k3.
    const double lo[3] = {boxMin_.x, boxMin_.y, boxMin_.z};
    const double hi[3] = {boxMax_.x, boxMax_.y, boxMax_.z};
    for (int k1 = 0; k1 < 3; ++k1) {
        for (int k2 = k1 + 1; k2 < 3; ++k2) {
            const int k3 = 3 - k1 - k2;
            for (int s1 = 0; s1 < 2; ++s1) {
                for (int s2 = 0; s2 < 2; ++s2) {
                    const int f1 = 2 * k1 + s1, f2 = 2 * k2 + s2;
                    const double c1 = s1 ? hi[k1] : lo[k1], c2 = s2 ? hi[k2] : lo[k2];
                    // Cuts along k3 come from both faces' lines crossing the edge.
                    std::vector<double> cuts;
                    for (int f : {f1, f2}) {
                        int ia, ib;
                        faceAxes(faces_[f].axis, ia, ib);
                        const std::vector<double> v = values(cand[ia == k3 ? 0 : 1][f]);
                        cuts.insert(cuts.end(), v.begin(), v.end());
                        // The edge is the line "face coordinate (ia == k3 ? b : a) = the
                        // other face's offset" of this face.
                        painters[f].distractorCrossings(ia == k3 ? 1 : 0, f == f1 ? c2 : c1, lo[k3],
                                                        hi[k3], cuts);
                    }
                    const auto pointAt = [&](double along, double in1, double in2) {
                        double w[3];
                        w[k1] = in1;
                        w[k2] = in2;
                        w[k3] = along;
                        return Vec3d(w[0], w[1], w[2]);
                    };
                    const double in1 = s1 ? -eps : eps, in2 = s2 ? -eps : eps;
                    const auto differs = [&](double s) {
                        const double i1 =
                            painters[f1].intensityAt(faceCoordinates(k1, pointAt(s, c1, c2 + in2)));
                        const double i2 =
                            painters[f2].intensityAt(faceCoordinates(k2, pointAt(s, c1 + in1, c2)));
                        return std::abs(i1 - i2) > minDiff;
                    };
                    std::vector<std::pair<double, double> > pieces;
                    boundaryIntervals(lo[k3], hi[k3], cuts, differs, pieces);
                    for (const auto& p : pieces) {
                        const Vec3d a = pointAt(p.first, c1, c2), b = pointAt(p.second, c1, c2);
                        out.push_back(
                            {Point3d(a[0], a[1], a[2]), Point3d(b[0], b[1], b[2]), "corner"});
                    }
                }
            }
        }
    }
    return out;
}

}  // namespace omnilines
}  // namespace cv
