// SPDX-License-Identifier: Apache-2.0
// The valid image area of LineImageDetector [BC §5, preprocessing]. The black surround of a
// fisheye or catadioptric image, the mirror rim and the camera's own reflection must never
// yield line-images: the image circle is itself a circle about the principal point and would
// vote for a false r_vl equal to its radius. Edges are only kept a margin inside this area.
#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "detector/detector_borders.hpp"
#include "detector/detector_internal.hpp"

namespace cv {
namespace omnilines {
namespace detection {

//! The q-quantile (0..1) of the 8-bit values of @p values, sampled every @p step rows and
//! columns.
static double quantile8u(const Mat& values, double q, int step = 1) {
    int hist[256] = {0};
    int total = 0;
    for (int r = 0; r < values.rows; r += step) {
        const uchar* p = values.ptr<uchar>(r);
        for (int c = 0; c < values.cols; c += step) {
            ++hist[p[c]];
            ++total;
        }
    }
    const double target = q * total;
    int acc = 0;
    for (int v = 0; v < 256; ++v) {
        acc += hist[v];
        if (acc >= target) return v;
    }
    return 255;
}

/** The grey level below which a pixel belongs to the dark surround, or -1 when the image has
    no dark surround. The corners are outside the image circle whenever there is a surround
    (a circle inside the frame, or a full-frame fisheye with dark corners), so a corner much
    darker than the scene marks one. */
static double surroundThreshold(const Mat& gray, double userThreshold) {
    if (userThreshold > 0) return userThreshold;
    const int side = std::min(gray.cols, gray.rows);
    const int s = std::min(side, std::max(4, side / 32));  // a tiny image is one corner
    double corner = 255;
    const Rect corners[4] = {Rect(0, 0, s, s), Rect(gray.cols - s, 0, s, s),
                             Rect(0, gray.rows - s, s, s),
                             Rect(gray.cols - s, gray.rows - s, s, s)};
    for (const Rect& r : corners) corner = std::min(corner, quantile8u(gray(r), 0.75));
    const double scene = quantile8u(gray, 0.75, 4);
    // A surround is black up to noise and compression; a dark scene region in a corner (a
    // door, a shadow) is not, and must stay valid.
    if (!(corner < 0.35 * scene && corner <= 40)) return -1;
    return corner + 0.2 * (scene - corner);
}

/** Pixels of @p gray (at half resolution) that are not surround: the dark components touching
    the image frame, and a dark blob on the principal point that does not (the camera seen in
    its own mirror). */
static void removeSurround(const Mat& gray, double t, Point2d principalPoint, Mat& validHalf) {
    Mat half;
    resize(gray, half, Size((gray.cols + 1) / 2, (gray.rows + 1) / 2), 0, 0, INTER_AREA);
    Mat dark;
    compare(half, t, dark, CMP_LE);
    // Thin dark structures (drawn lines, dark edges) are not surround: open them away.
    morphologyEx(dark, dark, MORPH_OPEN, getStructuringElement(MORPH_ELLIPSE, Size(3, 3)));
    Mat labels, stats, centroids;
    const int n = connectedComponentsWithStats(dark, labels, stats, centroids, 8, CV_32S);
    std::vector<uchar> invalid(n, 0);
    const int W = half.cols, H = half.rows;
    const Point pp(cvRound(principalPoint.x / 2), cvRound(principalPoint.y / 2));
    const bool ppInside = pp.x >= 0 && pp.y >= 0 && pp.x < W && pp.y < H;
    const int ppLabel = ppInside ? labels.at<int>(pp) : 0;
    for (int i = 1; i < n; ++i) {
        const int x = stats.at<int>(i, CC_STAT_LEFT), y = stats.at<int>(i, CC_STAT_TOP);
        const int w = stats.at<int>(i, CC_STAT_WIDTH), h = stats.at<int>(i, CC_STAT_HEIGHT);
        const bool touchesFrame = x == 0 || y == 0 || x + w == W || y + h == H;
        const bool reflection =
            i == ppLabel && stats.at<int>(i, CC_STAT_AREA) < 0.15 * double(W) * H;
        invalid[i] = touchesFrame || reflection;
    }
    validHalf.create(half.size(), CV_8UC1);
    for (int r = 0; r < H; ++r) {
        const int* l = labels.ptr<int>(r);
        uchar* v = validHalf.ptr<uchar>(r);
        for (int c = 0; c < W; ++c) v[c] = invalid[l[c]] ? 0 : 255;
    }
}

/** The polarity of a user mask under MASK_POLARITY_AUTO: the valid side holds the scene, so it
    has the denser edges (per pixel) and, failing a clear difference, the brighter pixels. True
    when the zero pixels are the valid ones. */
static bool maskIsInverted(const Mat& gray, const Mat& edges, const Mat& nonzero) {
    const double n1 = countNonZero(nonzero), n0 = double(nonzero.total()) - n1;
    if (n1 == 0) return true;
    if (n0 == 0) return false;
    Mat zero;
    bitwise_not(nonzero, zero);
    const double e1 = countNonZero(edges & nonzero) / n1, e0 = countNonZero(edges & zero) / n0;
    if (e0 > 1.5 * e1 + 1e-4) return true;
    if (e1 > 1.5 * e0 + 1e-4) return false;
    return mean(gray, zero)[0] > 1.5 * mean(gray, nonzero)[0] + 1;
}

//! Clears the pixels of @p valid outside (or inside) the circle (c, radius).
static void keepCircle(Mat& valid, Point2d c, double radius, bool inside) {
    Mat disk(valid.size(), CV_8UC1, Scalar(inside ? 0 : 255));
    const int shift = 4;
    circle(disk, Point(cvRound(c.x * (1 << shift)), cvRound(c.y * (1 << shift))),
           std::max(0, cvRound(radius * (1 << shift))), Scalar(inside ? 255 : 0), FILLED, LINE_8,
           shift);
    bitwise_and(valid, disk, valid);
}

void computeValidArea(const Mat& gray, const EdgeBuffers& edges, const Mat& userMask,
                      Point2d principalPoint, const LineImageDetector::Params& params, Mat& valid,
                      ValidArea& info) {
    CV_Assert(gray.type() == CV_8UC1);
    info = ValidArea();
    // A square margin (a separable erosion) is at least the requested distance in every
    // direction; the half-resolution surround costs one more pixel.
    int margin = params.maskMargin;
    if (!userMask.empty()) {
        compare(userMask, 0, valid, CMP_GT);
        bool inverted = params.maskPolarity == MASK_ZERO_IS_VALID;
        if (params.maskPolarity == MASK_POLARITY_AUTO)
            inverted = maskIsInverted(gray, edges.edges, valid);
        if (inverted) bitwise_not(valid, valid);
        info.source = inverted ? VALID_AREA_MASK_INVERTED : VALID_AREA_MASK;
    } else {
        const double t = surroundThreshold(gray, params.darkThreshold);
        if (t > 0) {
            Mat half;
            removeSurround(gray, t, principalPoint, half);
            resize(half, valid, gray.size(), 0, 0, INTER_NEAREST);
            margin += 1;
            // A threshold that removed nearly everything was wrong: keep the whole image.
            if (countNonZero(valid) < 0.02 * double(gray.cols) * gray.rows) valid.setTo(255);
        } else {
            valid.create(gray.size(), CV_8UC1);
            valid.setTo(255);
        }
        if (params.findBorders) {
            // The outer border and the inner occlusion, each with a margin that grows with its
            // radius: the blur, the halo and the chromatic fringe of a rim scale with it.
            ImageBorders borders;
            findImageBorders(edges.edges, edges.gradX, edges.gradY, principalPoint, borders);
            if (const BorderCircle* o = borders.outerCircle()) {
                info.outerFound = true;
                info.outerCentre = o->centre;
                info.outerRadius = o->radius;
                keepCircle(valid, o->centre, o->radius - 0.5 - 0.005 * o->radius, true);
            }
            if (const BorderCircle* in = borders.innerCircle()) {
                info.innerFound = true;
                info.innerCentre = in->centre;
                info.innerRadius = in->radius;
                keepCircle(valid, in->centre, in->radius + 1 + 0.03 * in->radius, false);
            }
        }
    }
    // Edges within the margin of the border (and of the image frame) never count.
    if (margin > 0) {
        const int k = 2 * margin + 1;
        erode(valid, valid, getStructuringElement(MORPH_RECT, Size(k, k)), Point(-1, -1), 1,
              BORDER_CONSTANT, Scalar(0));
    }
    info.marginPx = margin;
    info.validFraction = countNonZero(valid) / double(valid.total());
}

}  // namespace detection
}  // namespace omnilines
}  // namespace cv
