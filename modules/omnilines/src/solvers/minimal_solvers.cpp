// SPDX-License-Identifier: Apache-2.0
// The two dispatchers the detector calls, and the allocation-free two-point normal.
#include <opencv2/omnilines/minimal_solvers.hpp>

#include "solvers/solver_common.hpp"

namespace cv {
namespace omnilines {

using namespace solvers;

int solveLineImageThreePoints(int model, double hyperFocal, const std::vector<Point2d>& centred,
                              std::vector<LineImageCandidate>* out) {
    requireSolvableModel(model, hyperFocal, "solveLineImageThreePoints");
    if (!out) CV_Error(Error::StsNullPtr, "solveLineImageThreePoints: out is null");
    out->clear();
    return models::modelOps(model).solveThreePoints(model, hyperFocal, centred, out);
}

int solveLineImageTwoPointsGradients(int model, double hyperFocal, int order,
                                     const std::vector<Point2d>& centred,
                                     const std::vector<Vec2d>& gradients,
                                     std::vector<LineImageCandidate>* out) {
    requireSolvableModel(model, hyperFocal, "solveLineImageTwoPointsGradients");
    if (order != 1 && order != 2)
        CV_Error_(Error::StsBadArg,
                  ("solveLineImageTwoPointsGradients: order must be 1 or 2 (got %d)", order));
    if (!out) CV_Error(Error::StsNullPtr, "solveLineImageTwoPointsGradients: out is null");
    out->clear();
    if (order == 1) return solveTwoPointsFirstOrder(model, hyperFocal, centred, gradients, out);
    return solveTwoPointsSecondOrder(model, hyperFocal, centred, gradients, out);
}

bool lineImageNormalFromTwoPoints(int model, double rvl, double hyperFocal, Point2d a, Point2d b,
                                  Vec3d* normal) {
    requireSolvableModel(model, hyperFocal, "lineImageNormalFromTwoPoints");
    if (!normal) CV_Error(Error::StsNullPtr, "lineImageNormalFromTwoPoints: normal is null");
    if (!(rvl > 0) || !std::isfinite(rvl)) return false;
    const Point2d pts[2] = {a, b};
    WorkPoint w[2];
    double scale;
    if (!prepareWorkPoints(pts, 2, mirrorSignOf(model), w, &scale)) return false;
    const double R = rvl / scale;
    if (!insideDomain(model, R, w, 2)) return false;
    return normalFromTwoWorkPoints(model, R, hyperFocal / scale, w[0], w[1], normal);
}

}  // namespace omnilines
}  // namespace cv
