// SPDX-License-Identifier: Apache-2.0
// Edge measurements for the line-direction experiments and tests: Canny edge points near a
// known curve, refined to sub-pixel along the gradient, and the image of a 3D segment in a
// perspective view. Internal (used by test/ and bench/).
#ifndef OMNILINES_SRC_VANISHING_EDGES_HPP
#define OMNILINES_SRC_VANISHING_EDGES_HPP

#include <opencv2/core.hpp>
#include <vector>

#include "opencv2/omnilines/rectification.hpp"

namespace cv {
namespace omnilines {
namespace vanishing_detail {

//! Edge map and gradients of one grey image.
struct EdgeImage {
    Mat edges;      //!< CV_8U Canny edges (255)
    Mat gradX;      //!< CV_32F Sobel x
    Mat gradY;      //!< CV_32F Sobel y
    Mat magnitude;  //!< CV_32F gradient magnitude
    Mat valid;      //!< CV_8U, 255 where edges may be used (empty: everywhere)
};

/** Canny (L2 gradient, aperture 3) with thresholds @p low and @p high on the Sobel magnitude.
    @p valid (optional) masks where edges count, eroded by 3 px so that the border of the
    field of view is not taken for an edge. */
EdgeImage detectEdges(const Mat& gray, double low, double high, const Mat& valid = Mat());

/** The sub-pixel maximum of the gradient magnitude along the gradient direction through edge
    pixel @p p (vertex of the parabola through three bilinear samples a pixel apart).
    @return false where the maximum is not well defined (no ridge, or more than a pixel away). */
bool refineEdgeSubpixel(const EdgeImage& e, Point p, Point2d* refined);

/** The edge points of @p curves[index]: edge pixels within @p band pixels of that polyline,
    farther than @p endMargin (along the polyline) from its ends, and not within @p band of any
    other polyline of @p curves (crossings and neighbours are ambiguous), refined to sub-pixel.
    Polylines are in pixel coordinates, consecutive points close together. */
std::vector<Point2d> edgePointsNearCurve(const EdgeImage& e,
                                         const std::vector<std::vector<Point2d> >& curves,
                                         size_t index, double band, double endMargin);

/** The visible image of the 3D segment p0 p1 (camera frame) in a perspective view: the part in
    front of the view (clipped at depth 1e-3 |p|) and inside the image, as two end pixels.
    @return false if nothing of it is visible. */
bool perspectiveSegment(const RectifiedView& view, const Vec3d& p0, const Vec3d& p1, Point2d* a,
                        Point2d* b);

//! Distance of @p p to the polyline @p curve, and the arc length of the closest point.
double distanceToPolyline(const std::vector<Point2d>& curve, Point2d p, double* arcLength);

}  // namespace vanishing_detail
}  // namespace omnilines
}  // namespace cv

#endif
