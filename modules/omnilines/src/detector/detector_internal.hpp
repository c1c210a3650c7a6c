// SPDX-License-Identifier: Apache-2.0
// Internals of LineImageDetector [BC §5]: the data passed between the stages and one function
// per stage. Each stage lives in its own detector_<stage>.cpp file.
#ifndef OMNILINES_SRC_DETECTOR_INTERNAL_HPP
#define OMNILINES_SRC_DETECTOR_INTERNAL_HPP

#include <cstdint>
#include <limits>
#include <opencv2/core.hpp>
#include <vector>

#include "geometry/line_image_geometry.hpp"
#include "models/camera_models.hpp"
#include "opencv2/omnilines/line_image_detector.hpp"

namespace cv {
namespace omnilines {
namespace detection {

/** Edge chains as a structure of arrays: chain c owns the points [begin[c], begin[c + 1]).
    (x, y) are pixel coordinates; (dx, dy) the low-pass filtered unit gradient direction. */
struct EdgeChains {
    std::vector<float> x, y, dx, dy;
    std::vector<int> begin{0};

    int count() const { return static_cast<int>(begin.size()) - 1; }
    int size(int c) const { return begin[c + 1] - begin[c]; }
    void clear() {
        x.clear();
        y.clear();
        dx.clear();
        dy.clear();
        begin.assign(1, 0);
    }
};

//! Buffers of the edge stage, kept by the detector between calls.
struct EdgeBuffers {
    Mat blurred, gradX, gradY, edges, work;
    std::vector<Point> trace, pixels;
    std::vector<float> rawDx, rawDy;
    EdgeChains raw;  //!< chains before splitting
};

//! Stage 1: the blurred image, its Sobel gradients and Canny edges, into @p buffers.
void computeEdges(const Mat& gray, const LineImageDetector::Params& params, EdgeBuffers& buffers);

/** @brief Stage 2: the valid image area (255 valid, 0 not) [BC §5 preprocessing].
    With @p userMask it is that mask, of the polarity params.maskPolarity says (decided from the
    image under MASK_POLARITY_AUTO: the valid side has the denser edges). Otherwise the dark
    surround is removed (pixels brighter than a threshold, holes filled except a dark hole
    around the principal point: the camera's reflection in a mirror), and the outer border and
    the inner occlusion (findImageBorders(), detector_borders.hpp) are cut away. The result is
    then eroded by params.maskMargin pixels. @p info describes what was decided. */
void computeValidArea(const Mat& gray, const EdgeBuffers& edges, const Mat& userMask,
                      Point2d principalPoint, const LineImageDetector::Params& params, Mat& valid,
                      ValidArea& info);

/** @brief Stage 3: the edges of @p buffers (computeEdges()) inside @p valid linked into chains
    with a low-pass filtered gradient orientation, split where the orientation jumps; chains
    shorter than params.minChainLength are dropped. */
void linkEdgeChains(const Mat& valid, const LineImageDetector::Params& params, EdgeBuffers& buffers,
                    EdgeChains& chains);

//! computeEdges() then linkEdgeChains(), for an image on its own.
void extractEdgeChains(const Mat& gray, const Mat& valid, const LineImageDetector::Params& params,
                       EdgeBuffers& buffers, EdgeChains& chains);

/** @brief True when chain @p c is (part of) a circle about the principal point: a circle fit
    (Kasa) follows it within 1 px RMS, its centre is within max(@p tolerancePx, 3% of its
    radius) of the principal point, and it spans more than @p minAngleRad of azimuth. The image
    circle, a mirror rim or the camera's reflection look like this and would vote for
    r_vl = their radius; so would only a line-image whose plane is within 1.7 deg of
    perpendicular to the axis (a para line-image is a circle of radius R / cos(beta) centred
    R tan(beta) from the principal point, beta the angle of n from z). */
bool isConcentricCircle(const EdgeChains& chains, int c, Point2d principalPoint, double tolerancePx,
                        double minAngleRad);

/** @brief How well the points @p idx (global indices, chain order) fit a circle about the
    principal point: the smallest spread (RMS about their mean, pixels) of their distances from a
    centre within max(@p tolerancePx, @p relativeTolerance times the radius) of
    @p principalPoint; infinity when they
    span @p minAngleRad of azimuth or less (too short to tell). A rim, a ring of the mirror or an
    occlusion circle fits at any elevation, where isConcentricPlane() catches only circles near
    the vanishing-line circle (a circle at elevation theta_0 is best fitted by a plane tilted
    |90 deg - theta_0| from perpendicular to the axis). A real line-image running tangent to such
    a circle bends away from it by D (1 - cos dphi), D = r'(theta_0) |sin theta_0 cos theta_0|
    less the tolerance: tens of pixels on a real lens, so over 20 deg its spread is a few tenths
    of a pixel, against the line-image fit's residual; the caller compares the two.
    @p below: a caller that only asks whether the spread is below this value gets, when the
    spread about the principal point exceeds it by more than the tolerance, that lower bound of
    the spread instead (moving the centre by t changes every distance by at most t); most
    line-images are far from any circle about the point, and the bound spares the centre scan. */
double concentricCircleSpread(const EdgeChains& chains, const std::vector<int>& idx,
                              Point2d principalPoint, double tolerancePx, double minAngleRad,
                              double below = std::numeric_limits<double>::infinity(),
                              double relativeTolerance = 0.03);

//! kappa = size * angle covered about the principal point (radians) [BC §5].
double chainKappa(const EdgeChains& chains, int c, Point2d principalPoint);
//! The same kappa for the points @p idx (global indices, in chain order).
double pointsKappa(const EdgeChains& chains, const std::vector<int>& idx, Point2d principalPoint);

/** @brief The chains with the largest kappa whose kappa sum first reaches @p fraction of the
    total (at least one when any chain has kappa > 0), sorted by decreasing kappa.
    Ties are broken by chain index so the selection is deterministic. */
std::vector<int> selectChainsByKappa(const std::vector<double>& kappa, double fraction);

//! What became of a line-image candidate.
enum CandidateVerdict {
    CANDIDATE_ACCEPTED = 0,
    CANDIDATE_CONCENTRIC = 1,  //!< a circle about the principal point (RejectionCounts::concentric)
    CANDIDATE_CURVED = 2,      //!< a curved contour (RejectionCounts::curved)
};

//! A line-image candidate of one chain: its inlier point indices (global, in chain order).
struct ChainLine {
    int chain = -1;
    Vec3d normal;
    double rvl = 0;
    std::vector<int> inliers;
    int verdict = CANDIDATE_ACCEPTED;  //!< a CandidateVerdict
};

/** True when the plane @p n is within @p tiltDegrees of perpendicular to the axis: its
    line-image is (nearly) a circle about the principal point, which in a real image is the rim,
    the occlusion or a ring of the mirror far more often than a line [BC eq 10 with n = z]. */
inline bool isConcentricPlane(const Vec3d& n, double tiltDegrees) {
    return std::abs(n[2]) >= norm(n) * std::cos(tiltDegrees * models::kPi / 180);
}

//! A candidate is a circle about the principal point (or a border's centre) unless its
//! line-image fits it this much better (RMS ratio): the evidence for a real line has to be
//! clear, not a tie [issue: rims as lines].
const double kConcentricAmbiguity = 1.5;
//! ... plus this floor (pixels), for candidates whose line-image residual is near zero.
const double kConcentricFloorPx = 0.1;

/** @brief True when the points @p inliers of the line-image (R, @p n) are a ring of a border of
    @p area (detector_border_rings.cpp): 90 % of them lie within 10 % of the outer radius of the
    outer border's circle or of the inner occlusion's, and a circle about that border's centre
    (within 2 px + 0.5 % of the radius) fits them no worse than kConcentricAmbiguity times the
    line-image's RMS residual plus kConcentricFloorPx. False when no outer border was found. */
bool isBorderRing(const EdgeChains& chains, const ModelEval& model, double R, const Vec3d& n,
                  const std::vector<int>& inliers, Point2d principalPoint, const ValidArea& area);

/** Marks CANDIDATE_CONCENTRIC the accepted @p lines that are rings of a border
    (isBorderRing()): at @p R, or at each line's own r_vl when @p R is 0. */
void markBorderRings(const EdgeChains& chains, const ModelEval& model, double R,
                     Point2d principalPoint, const ValidArea& area, std::vector<ChainLine>& lines);

/** True when the points @p inliers (chain order) miss the line-image (R, n) systematically: the
    cubic part of their signed residuals (residualStructure()) exceeds @p maxAmplitudePx and
    three times what their edge noise alone would leave. */
bool misfitsLineImage(const ModelEval& model, double R, const Vec3d& n, const EdgeChains& chains,
                      const std::vector<int>& inliers, Point2d principalPoint,
                      double maxAmplitudePx);

/** @brief Marks CANDIDATE_CURVED the accepted @p lines that misfit their line-image
    (misfitsLineImage() with params.maxSystematicResidualPx): at @p R, or at each line's own
    r_vl when @p R is 0. At a common @p R a line is kept when its own r_vl, within
    3 @p rvlScatter (relative) of R, fits it without a systematic residual: a real line of a
    lens that is not an ideal model (detector_curved.cpp). */
void markCurvedLines(const EdgeChains& chains, const ModelEval& model, double R,
                     Point2d principalPoint, const LineImageDetector::Params& params,
                     double rvlScatter, std::vector<ChainLine>& lines);

/** Moves the candidates that are not CANDIDATE_ACCEPTED out of @p lines, counting them into
    @p counts. */
void countRejected(std::vector<ChainLine>& lines, RejectionCounts& counts);

/** @brief Stage 5: RANSAC with a minimal solver on the selected chains [BC Algorithm 1].
    Runs over chains with cv::parallel_for_; chain i's generator is seeded from
    (params.seed, chain index), so the output does not depend on thread scheduling. Rejected
    candidates (concentric) are returned with their verdict; their points are taken from the
    chain like an accepted one's. */
void ransacUncalibrated(const EdgeChains& chains, const std::vector<int>& selected,
                        const ModelEval& model, Point2d principalPoint, double rvlLo, double rvlHi,
                        const LineImageDetector::Params& params, std::vector<ChainLine>& out);

/** @brief Extraction with a known calibration (re-extraction): RANSAC over every given chain
    with the two-point calibrated line-image [BC eq 12] and a threshold in pixels. */
void ransacCalibrated(const EdgeChains& chains, const std::vector<int>& chainIds,
                      const ModelEval& model, double R, Point2d principalPoint,
                      const LineImageDetector::Params& params, std::vector<ChainLine>& out);

/** @brief Joins the pieces of one 3D line among the line-images of stage 5, before r_vl is
    known (detector_join.cpp): pieces whose normals at the provisional r_vl @p R0 agree within a
    few degrees and whose arcs continue each other (no overlap) are joined when every piece keeps
    85 % of its points within params.thresholdPx of the union's own best line-image (its own r_vl
    in [R0 / 1.5, 1.5 R0] and [rvlLo, rvlHi], fitLineRvl()). Greedy, longest pieces first.
    @p lines is replaced by the groups, each with the union's r_vl and normal. */
void joinPieces(const EdgeChains& chains, const ModelEval& model, double R0, double rvlLo,
                double rvlHi, Point2d principalPoint, const LineImageDetector::Params& params,
                std::vector<ChainLine>& lines);

/** @brief Groups the pieces of one line-image spread over several chains (detector_merge.cpp):
    the line-images @p lines and the runs of unused chain points that one plane fits are joined
    when their normals agree within 2 deg and 90 % of each piece's points lie within
    params.thresholdPx of the joint curve; new groups need two pieces, minInliers points and
    minExtentDegrees. @p lines is replaced by the groups. */
void mergePieces(const EdgeChains& chains, const ModelEval& model, double R, Point2d principalPoint,
                 const LineImageDetector::Params& params, std::vector<ChainLine>& lines);

/** @brief Joint robust refinement of r_vl and all normals (NLopt, Cauchy loss on the
    first-order geometric distance). R stays within [R0 / 1.5, 1.5 R0] and [rvlLo, rvlHi].
    @p normals are updated in place.
    @return the refined r_vl, or @p R0 (normals untouched) when the optimiser fails or returns
    a non-finite or worse result. @p ok tells which. */
double refineJointly(const ModelEval& model, double R0, double rvlLo, double rvlHi,
                     const EdgeChains& chains, std::vector<ChainLine>& lines,
                     Point2d principalPoint, const LineImageDetector::Params& params, bool& ok);

//! A 64-bit mix of (seed, index), the seed of one chain's generator.
uint64_t chainSeed(int seed, int index);

}  // namespace detection
}  // namespace omnilines
}  // namespace cv

#endif
