// SPDX-License-Identifier: Apache-2.0
// The grey level of a point of a scene face: its curved distractors (cables over ellipses), then
// its patches and checkerboard; the shapes prepared once (catenary parameter, ellipse rotation)
// and, for the renderer, found through a grid of the face.
#ifndef OMNILINES_SRC_SYNTHETIC_SCENE_PAINTER_HPP
#define OMNILINES_SRC_SYNTHETIC_SCENE_PAINTER_HPP

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "opencv2/omnilines/synthetic_scene.hpp"

namespace cv {
namespace omnilines {
namespace scene_detail {

//! The patches and the checkerboard of a face (no distractors); see FacePainter::regionAt.
inline double baseRegionAt(const SceneFace& f, int faceIndex, Point2d ab, int64_t& region) {
    for (int i = static_cast<int>(f.patches.size()) - 1; i >= 0; --i) {
        const Rect2d& r = f.patches[i].area;
        if (ab.x >= r.x && ab.x < r.x + r.width && ab.y >= r.y && ab.y < r.y + r.height) {
            region = static_cast<int64_t>(faceIndex) | (static_cast<int64_t>(i + 1) << 3);
            return f.patches[i].intensity;
        }
    }
    if (f.tileSize.width > 0 && f.tileSize.height > 0) {
        const int64_t ci =
            static_cast<int64_t>(std::floor((ab.x - f.tileOrigin.x) / f.tileSize.width));
        const int64_t cj =
            static_cast<int64_t>(std::floor((ab.y - f.tileOrigin.y) / f.tileSize.height));
        region =
            static_cast<int64_t>(faceIndex) | ((ci & 0xFFFFFF) << 16) | ((cj & 0xFFFFFF) << 40);
        return ((ci + cj) & 1) ? f.tileIntensity : f.intensity;
    }
    region = faceIndex;
    return f.intensity;
}

//! A SceneEllipse with its rotation and bounds computed once.
class EllipseShape {
  public:
    explicit EllipseShape(const SceneEllipse& e);
    bool contains(Point2d ab) const;
    //! Where the line p + s d crosses the outline: 0 or 2 values of s.
    void crossings(Point2d p, Point2d d, std::vector<double>& s) const;
    //! The outline point at parameter t (radians) and its outward normal.
    Point2d outline(double t, Point2d& normal) const;
    const Rect2d& bounds() const { return bounds_; }
    const SceneEllipse& ellipse() const { return e_; }

  private:
    SceneEllipse e_;
    double cosA_, sinA_;
    Rect2d bounds_;
};

/** A SceneCable with its catenary parameter solved once. In the cable's own coordinates t (along)
    and s (across), the centre line is s = curve(t) and the band |s - curve(t)| < thickness(t),
    plus the end caps. */
class CableShape {
  public:
    explicit CableShape(const SceneCable& c);
    double curve(double t) const;
    double slope(double t) const;
    //! Half-thickness across: halfWidth sqrt(1 + slope^2).
    double thickness(double t) const;
    bool contains(Point2d ab) const;
    /** Where the line "face coordinate @p fixedCoordinate = @p value" (0: a, 1: b) crosses the
        band's edges or the caps, as values of the other coordinate in [lo, hi]. Band crossings
        along the cable are found by sampling every halfWidth / 4 and bisection. */
    void crossings(int fixedCoordinate, double value, double lo, double hi,
                   std::vector<double>& out) const;
    //! Face coordinates of the cable coordinates (t, s).
    Point2d toFace(double t, double s) const;
    /** Small boxes (face coordinates) that together hold the whole cable, pieces of the band
        about @p step long along it and the caps: what the renderer's grid files it under. */
    void coverBoxes(double step, std::vector<Rect2d>& out) const;
    const Rect2d& bounds() const { return bounds_; }
    const SceneCable& cable() const { return c_; }

  private:
    SceneCable c_;
    double catenary_ = 0;  // c of the catenary; 0: no sag
    double middle_ = 0, halfSpan_ = 0;
    Rect2d bounds_;
};

/** The intensity of a face at face coordinates, with region ids for the adaptive
    supersampling. With @p indexed, the shapes are found through a grid of cells about 0.25 m
    wide (the renderer); without, by a scan (single queries). */
class FacePainter {
  public:
    FacePainter(const SceneFace& face, bool indexed);
    /** Grey level at (a, b) and the id of the region holding it: face index, patch index (or
        none) and checkerboard cell packed into 64 bits; a distractor d (ellipses first, then
        cables) has id face | (d + 1) << 3 | 1 << 62. Two samples with the same id see the same
        constant-intensity region. */
    double regionAt(int faceIndex, Point2d ab, int64_t& region) const {
        if (hasDistractors()) {
            double intensity;
            const int d = distractorAt(ab, intensity);
            if (d >= 0) {
                region = static_cast<int64_t>(faceIndex) | (static_cast<int64_t>(d + 1) << 3) |
                         (static_cast<int64_t>(1) << 62);
                return intensity;
            }
        }
        return baseRegionAt(*face_, faceIndex, ab, region);
    }
    double intensityAt(Point2d ab) const {
        int64_t region;
        return regionAt(0, ab, region);
    }
    //! Values of the running coordinate in [lo, hi] where the line "coordinate @p fixed =
    //! @p value" enters or leaves a distractor (appended to @p out).
    void distractorCrossings(int fixed, double value, double lo, double hi,
                             std::vector<double>& out) const;
    bool hasDistractors() const { return !ellipses_.empty() || !cables_.empty(); }
    const std::vector<EllipseShape>& ellipses() const { return ellipses_; }
    const std::vector<CableShape>& cables() const { return cables_; }
    const SceneFace& face() const { return *face_; }

  private:
    //! The top distractor at (a, b) and its intensity, or -1.
    int distractorAt(Point2d ab, double& intensity) const;
    //! The top distractor at (a, b) among candidates (ascending painting order), or -1.
    int topDistractor(Point2d ab, const int* begin, const int* end) const;
    bool distractorContains(int d, Point2d ab) const;

    const SceneFace* face_;
    std::vector<EllipseShape> ellipses_;
    std::vector<CableShape> cables_;
    std::vector<int> all_;  // 0..n-1, the unindexed candidate list
    //! The grid cell of a face coordinate, clamped to the grid (truncation is the floor there).
    int cellCol(double a) const {
        return std::min(cols_ - 1, std::max(0, static_cast<int>((a - face_->extent.x) * invCell_)));
    }
    int cellRow(double b) const {
        return std::min(rows_ - 1, std::max(0, static_cast<int>((b - face_->extent.y) * invCell_)));
    }

    // The grid: cells of cell_ metres over the face extent, each the distractors meeting it
    // (cell k: cellItems_[cellStart_[k] .. cellStart_[k + 1])).
    bool indexed_ = false;
    double cell_ = 1, invCell_ = 1;
    int cols_ = 0, rows_ = 0;
    std::vector<int> cellStart_, cellItems_;
};

}  // namespace scene_detail
}  // namespace omnilines
}  // namespace cv

#endif
