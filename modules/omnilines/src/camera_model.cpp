// SPDX-License-Identifier: Apache-2.0
// CameraModel: the public face of the model registry in camera_models.hpp.
#include "opencv2/omnilines/camera_model.hpp"

#include <cmath>

#include "camera_models.hpp"

namespace cv {
namespace omnilines {

namespace models {

template <class M>
static ModelOps makeOps(int mirrorSign, bool radiusIsClosed) {
    return ModelOps{&M::radius,       &M::elevation, &M::alpha,  &M::dAlpha,    &M::d2Alpha,
                    &M::maxElevation, &M::native,    mirrorSign, radiusIsClosed};
}

const ModelOps& modelOps(int type) {
    static const ModelOps table[CAMERA_MODEL_COUNT] = {
        makeOps<Perspective>(+1, false),   makeOps<Para>(-1, false),
        makeOps<Hyper>(-1, false),         makeOps<Equiangular>(+1, false),
        makeOps<Stereographic>(+1, false), makeOps<Orthographic>(+1, true),
        makeOps<Equisolid>(+1, false),
    };
    CV_Assert(type >= 0 && type < CAMERA_MODEL_COUNT);
    return table[type];
}

}  // namespace models

using models::kInf;
using models::kPi;

static const char* const kModelNames[CAMERA_MODEL_COUNT] = {
    "perspective", "para", "hyper", "equiangular", "stereographic", "orthographic", "equisolid"};

std::string cameraModelName(int type) {
    if (type < 0 || type >= CAMERA_MODEL_COUNT)
        CV_Error_(Error::StsBadArg, ("unknown camera model id %d", type));
    return kModelNames[type];
}

int cameraModelFromName(const std::string& name) {
    for (int i = 0; i < CAMERA_MODEL_COUNT; ++i)
        if (name == kModelNames[i]) return i;
    std::string valid;
    for (int i = 0; i < CAMERA_MODEL_COUNT; ++i)
        valid += (i ? ", " : "") + std::string(kModelNames[i]);
    CV_Error(Error::StsBadArg, "unknown camera model '" + name + "' (valid: " + valid + ")");
}

std::vector<std::string> cameraModelNames() {
    return std::vector<std::string>(kModelNames, kModelNames + CAMERA_MODEL_COUNT);
}

CameraModel::CameraModel()
    : type_(MODEL_EQUIANGULAR), rvl_(500.0), principalPoint_(0, 0), hyperFocal_(0) {}

CameraModel::CameraModel(int type, double rvl, Point2d principalPoint, double hyperFocal)
    : type_(type), rvl_(rvl), principalPoint_(principalPoint), hyperFocal_(0) {
    if (type < 0 || type >= CAMERA_MODEL_COUNT)
        CV_Error_(Error::StsBadArg, ("unknown camera model id %d", type));
    if (!std::isfinite(principalPoint.x) || !std::isfinite(principalPoint.y))
        CV_Error(Error::StsBadArg, "the principal point must be finite");
    if (type == MODEL_PERSPECTIVE) {
        if (!(std::isfinite(hyperFocal) && hyperFocal > 0))
            CV_Error(Error::StsBadArg, "a perspective camera needs a finite focal length > 0");
        rvl_ = kInf;
        hyperFocal_ = hyperFocal;
        return;
    }
    if (!(std::isfinite(rvl) && rvl > 0))
        CV_Error_(Error::StsBadArg, ("r_vl must be finite and > 0 (got %g)", rvl));
    if (type == MODEL_HYPER) {
        if (!(std::isfinite(hyperFocal) && hyperFocal > 0))
            CV_Error_(
                Error::StsBadArg,
                ("a hypercatadioptric camera needs a finite focal f > 0 (got %g)", hyperFocal));
        hyperFocal_ = hyperFocal;
    }
}

CameraModel CameraModel::perspective(double focal, Point2d principalPoint) {
    return CameraModel(MODEL_PERSPECTIVE, kInf, principalPoint, focal);
}

CameraModel CameraModel::fromNativeParameter(int type, double native, Point2d principalPoint,
                                             double xi) {
    if (!(std::isfinite(native) && native > 0))
        CV_Error_(Error::StsBadArg,
                  ("the model parameter must be finite and > 0 (got %g)", native));
    switch (type) {
        case MODEL_PERSPECTIVE:
            return perspective(native, principalPoint);
        case MODEL_PARA:
        case MODEL_STEREOGRAPHIC:
            return CameraModel(type, 2 * native, principalPoint);
        case MODEL_EQUIANGULAR:
            return CameraModel(type, native * kPi / 2, principalPoint);
        case MODEL_ORTHOGRAPHIC:
            return CameraModel(type, native, principalPoint);
        case MODEL_EQUISOLID:
            return CameraModel(type, std::sqrt(2.0) * native, principalPoint);
        case MODEL_HYPER: {
            if (!(xi > 0 && xi < 1))
                CV_Error_(Error::StsBadArg, ("hyper needs 0 < xi < 1 (got %g)", xi));
            // xi = cos(chi), r_vl = f tan(chi)  [BC Table 2]
            return CameraModel(type, native * std::sqrt(1 - xi * xi) / xi, principalPoint, native);
        }
        default:
            CV_Error_(Error::StsBadArg, ("unknown camera model id %d", type));
    }
}

CameraModel CameraModel::withRvl(double rvl) const {
    return CameraModel(type_, rvl, principalPoint_, hyperFocal_);
}

CameraModel CameraModel::withPrincipalPoint(Point2d principalPoint) const {
    return CameraModel(type_, rvl_, principalPoint, hyperFocal_);
}

static models::ModelParams paramsOf(double rvl, double f) {
    return models::ModelParams{rvl, f};
}

int CameraModel::mirrorSign() const {
    return models::modelOps(type_).mirrorSign;
}
bool CameraModel::isCatadioptric() const {
    return type_ == MODEL_PARA || type_ == MODEL_HYPER;
}

double CameraModel::nativeParameter() const {
    return models::modelOps(type_).native(paramsOf(rvl_, hyperFocal_));
}

double CameraModel::xi() const {
    switch (type_) {
        case MODEL_PARA:
        case MODEL_STEREOGRAPHIC:
            return 1.0;
        case MODEL_HYPER:
            return models::Hyper::xi(paramsOf(rvl_, hyperFocal_));
        default:
            return 0.0;
    }
}

double CameraModel::alpha(double r) const {
    return models::modelOps(type_).alpha(r, paramsOf(rvl_, hyperFocal_));
}
double CameraModel::dAlpha(double r) const {
    return models::modelOps(type_).dAlpha(r, paramsOf(rvl_, hyperFocal_));
}
double CameraModel::d2Alpha(double r) const {
    return models::modelOps(type_).d2Alpha(r, paramsOf(rvl_, hyperFocal_));
}

double CameraModel::K1() const {
    if (type_ == MODEL_ORTHOGRAPHIC || type_ == MODEL_PERSPECTIVE) return kInf;
    return dAlpha(rvl_);
}

double CameraModel::K2() const {
    if (type_ == MODEL_ORTHOGRAPHIC || type_ == MODEL_PERSPECTIVE) return kInf;
    return d2Alpha(rvl_) * rvl_;
}

double CameraModel::maxElevation() const {
    return models::modelOps(type_).maxElevation(paramsOf(rvl_, hyperFocal_));
}

double CameraModel::maxRadius() const {
    const models::ModelOps& ops = models::modelOps(type_);
    const models::ModelParams p = paramsOf(rvl_, hyperFocal_);
    switch (type_) {
        case MODEL_PERSPECTIVE:
        case MODEL_PARA:
        case MODEL_STEREOGRAPHIC:
        case MODEL_HYPER:
            return kInf;
        default:
            return ops.radius(ops.maxElevation(p), p);
    }
}

double CameraModel::elevationFromRadius(double r) const {
    if (!(r >= 0) || !std::isfinite(r)) return std::numeric_limits<double>::quiet_NaN();
    const double rmax = maxRadius();
    const bool closed = models::modelOps(type_).radiusIsClosed;
    if (r > rmax || (!closed && r == rmax)) return std::numeric_limits<double>::quiet_NaN();
    return models::modelOps(type_).elevation(r, paramsOf(rvl_, hyperFocal_));
}

double CameraModel::radiusFromElevation(double phi) const {
    const double pmax = maxElevation();
    const bool closed = models::modelOps(type_).radiusIsClosed;
    if (!(phi >= 0) || phi > pmax || (!closed && phi == pmax))
        return std::numeric_limits<double>::quiet_NaN();
    return models::modelOps(type_).radius(phi, paramsOf(rvl_, hyperFocal_));
}

bool CameraModel::pixelToRay(Point2d pixel, Vec3d& ray) const {
    const double x = pixel.x - principalPoint_.x, y = pixel.y - principalPoint_.y;
    const double r = std::hypot(x, y);
    const double phi = elevationFromRadius(r);
    if (!std::isfinite(phi)) return false;
    if (r == 0) {
        ray = Vec3d(0, 0, 1);
        return true;
    }
    const double s = std::sin(phi) / r;
    ray = Vec3d(s * x, s * mirrorSign() * y, std::cos(phi));
    return true;
}

bool CameraModel::rayToPixel(const Vec3d& ray, Point2d& pixel) const {
    const double rho = std::hypot(ray[0], ray[1]);
    const double norm = std::hypot(rho, ray[2]);
    if (!(norm > 0) || !std::isfinite(norm)) return false;
    const double phi = std::atan2(rho, ray[2]);
    const double r = radiusFromElevation(phi);
    if (!std::isfinite(r)) return false;
    if (rho == 0) {
        pixel = principalPoint_;
        return true;
    }
    pixel = Point2d(principalPoint_.x + r * ray[0] / rho,
                    principalPoint_.y + mirrorSign() * r * ray[1] / rho);
    return true;
}

void CameraModel::write(FileStorage& fs) const {
    fs << "model" << name();
    if (type_ == MODEL_PERSPECTIVE)
        fs << "focal" << hyperFocal_;
    else
        fs << "r_vl" << rvl_;
    fs << "principal_point" << std::vector<double>{principalPoint_.x, principalPoint_.y};
    if (type_ == MODEL_HYPER) fs << "hyper_focal" << hyperFocal_;
}

void CameraModel::read(const FileNode& node) {
    if (node.empty() || !node.isMap())
        CV_Error(Error::StsParseError, "camera model: expected a map");
    const FileNode modelNode = node["model"];
    if (!modelNode.isString()) CV_Error(Error::StsParseError, "camera model: missing 'model'");
    const int type = cameraModelFromName(modelNode.string());
    std::vector<double> pp;
    const FileNode ppNode = node["principal_point"];
    if (!ppNode.isSeq() || ppNode.size() != 2)
        CV_Error(Error::StsParseError, "camera model: 'principal_point' must be [u, v]");
    ppNode >> pp;
    const auto number = [&](const char* key) {
        const FileNode n = node[key];
        if (!n.isReal() && !n.isInt())
            CV_Error(Error::StsParseError,
                     std::string("camera model: missing or non-numeric '") + key + "'");
        return static_cast<double>(n);
    };
    if (type == MODEL_PERSPECTIVE) {
        *this = perspective(number("focal"), Point2d(pp[0], pp[1]));
    } else {
        const double f = type == MODEL_HYPER ? number("hyper_focal") : 0.0;
        *this = CameraModel(type, number("r_vl"), Point2d(pp[0], pp[1]), f);
    }
}

}  // namespace omnilines
}  // namespace cv
