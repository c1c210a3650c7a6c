// SPDX-License-Identifier: Apache-2.0
// Vanishing directions and points from line-images, and angles between line directions
// [BA §6, Table 3]: on the sphere, d = n1 x n2 for every central model.
#include "opencv2/omnilines/vanishing_points.hpp"

#include <cmath>
#include <limits>

namespace cv {
namespace omnilines {

static bool unitOf(const Vec3d& v, Vec3d* unit) {
    const double n = norm(v);
    if (!(n > 0) || !std::isfinite(n)) return false;
    *unit = v / n;
    return true;
}

bool vanishingDirection(const Vec3d& normal1, const Vec3d& normal2, Vec3d& direction,
                        double minAngleDegrees) {
    if (!std::isfinite(minAngleDegrees))
        CV_Error(Error::StsBadArg, "vanishingDirection: minAngleDegrees must be finite");
    Vec3d a, b;
    if (!unitOf(normal1, &a) || !unitOf(normal2, &b)) return false;
    const Vec3d d = a.cross(b);
    // |a x b| = sin of the angle between the planes (as undirected normals).
    const double s = norm(d);
    if (!(s >= std::sin(std::max(0.0, minAngleDegrees) * CV_PI / 180)) || !(s > 0)) return false;
    direction = d / s;
    return true;
}

bool vanishingDirectionFromNormals(const std::vector<Vec3d>& normals, Vec3d& direction) {
    Matx33d scatter = Matx33d::zeros();
    int used = 0;
    for (const Vec3d& n : normals) {
        Vec3d u;
        if (!unitOf(n, &u)) continue;
        scatter += u * u.t();
        ++used;
    }
    if (used < 2) return false;
    Matx31d values;
    Matx33d vectors;
    eigen(scatter, values, vectors);  // descending eigenvalues, eigenvectors as rows
    // All normals parallel: the two smallest eigenvalues vanish together and d is undefined.
    if (!(values(1) > 1e-9 * values(0))) return false;
    const Vec3d d(vectors(2, 0), vectors(2, 1), vectors(2, 2));
    return unitOf(d, &direction);
}

bool vanishingDirectionOfLineImages(const LineImage& line1, const LineImage& line2,
                                    Vec3d& direction) {
    return vanishingDirection(line1.normal(), line2.normal(), direction);
}

int vanishingPoints(const CameraModel& camera, const Vec3d& direction,
                    std::vector<Point2d>& points) {
    points.clear();
    Vec3d d;
    if (!unitOf(direction, &d)) return 0;
    Point2d p;
    if (camera.rayToPixel(d, p)) points.push_back(p);
    if (camera.rayToPixel(-d, p)) points.push_back(p);
    return static_cast<int>(points.size());
}

double angleBetweenLines(const Vec3d& direction1, const Vec3d& direction2) {
    Vec3d a, b;
    if (!unitOf(direction1, &a) || !unitOf(direction2, &b))
        return std::numeric_limits<double>::quiet_NaN();
    // atan2 of |a x b| and |a . b| is accurate near 0 and 90 degrees alike.
    return std::atan2(norm(a.cross(b)), std::abs(a.dot(b))) * 180 / CV_PI;
}

}  // namespace omnilines
}  // namespace cv
