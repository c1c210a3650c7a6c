// SPDX-License-Identifier: Apache-2.0
// CameraModel: the public face of the model registry in camera_models.hpp.
#include "opencv2/omnilines/camera_model.hpp"

#include <cmath>
#include <memory>

#include "models/camera_models.hpp"
#include "models/radial_distortion.hpp"

namespace cv {
namespace omnilines {

namespace models {

//! The registry: one table per model, each allocated once so that the pointers ModelEval holds
//! stay valid when a model is added.
static std::vector<std::unique_ptr<ModelOps> >& registry() {
    static std::vector<std::unique_ptr<ModelOps> > table = [] {
        std::vector<std::unique_ptr<ModelOps> > t;
        for (const ModelOps& m : BuiltinModels::tables()) {
            CV_Assert(m.id == static_cast<int>(t.size()));  // ids follow the list
            t.emplace_back(new ModelOps(m));
        }
        CV_Assert(t.size() == static_cast<size_t>(CAMERA_MODEL_COUNT));
        return t;
    }();
    return table;
}

bool isRegistered(int type) {
    return type >= 0 && type < modelCount();
}

int modelCount() {
    return static_cast<int>(registry().size());
}

const ModelOps& modelOps(int type) {
    const std::vector<std::unique_ptr<ModelOps> >& r = registry();
    if (static_cast<size_t>(type) >= r.size())
        CV_Error_(Error::StsBadArg, ("unknown camera model id %d", type));
    return *r[type];
}

int registerModel(ModelOps ops) {
    ops.id = modelCount();
    for (const std::unique_ptr<ModelOps>& m : registry())
        if (std::string(m->name) == ops.name)
            CV_Error(Error::StsBadArg,
                     std::string("registerModel: '") + ops.name + "' is already a camera model");
    registry().emplace_back(new ModelOps(ops));
    return ops.id;
}

//! The aliases of a table, split at the commas.
static std::vector<std::string> aliasesOf(const ModelOps& m) {
    std::vector<std::string> out;
    std::string current;
    for (const char* c = m.aliases; *c; ++c) {
        if (*c == ',') {
            if (!current.empty()) out.push_back(current);
            current.clear();
        } else if (*c != ' ') {
            current += *c;
        }
    }
    if (!current.empty()) out.push_back(current);
    return out;
}

}  // namespace models

using models::kInf;
using models::kPi;

int cameraModelCount() {
    return models::modelCount();
}

std::string cameraModelName(int type) {
    return models::modelOps(type).name;
}

std::vector<std::string> cameraModelAliases(int type) {
    return models::aliasesOf(models::modelOps(type));
}

std::string cameraModelDescription(int type) {
    const models::ModelOps& m = models::modelOps(type);
    std::string formula = m.formula;
    if (formula.size() < 25) formula.resize(25, ' ');
    return formula + " " + m.parameter;
}

int cameraModelFromName(const std::string& name) {
    for (int i = 0; i < models::modelCount(); ++i) {
        if (name == models::modelOps(i).name) return i;
        for (const std::string& a : cameraModelAliases(i))
            if (name == a) return i;
    }
    std::string valid;
    for (int i = 0; i < models::modelCount(); ++i)
        valid += (i ? ", " : "") + std::string(models::modelOps(i).name);
    CV_Error(Error::StsBadArg, "unknown camera model '" + name + "' (valid: " + valid + ")");
}

std::vector<std::string> cameraModelNames() {
    std::vector<std::string> names;
    for (int i = 0; i < models::modelCount(); ++i) names.push_back(models::modelOps(i).name);
    return names;
}

bool cameraModelHasRvl(int type) {
    return models::modelOps(type).hasRvl;
}

bool cameraModelNeedsHyperFocal(int type) {
    return models::modelOps(type).needsFocal;
}

CameraModel::CameraModel()
    : type_(MODEL_EQUIANGULAR), rvl_(500.0), principalPoint_(0, 0), hyperFocal_(0) {}

CameraModel::CameraModel(int type, double rvl, Point2d principalPoint, double hyperFocal)
    : type_(type), rvl_(rvl), principalPoint_(principalPoint), hyperFocal_(0) {
    const models::ModelOps& m = models::modelOps(type);  // throws for an unknown id
    if (!std::isfinite(principalPoint.x) || !std::isfinite(principalPoint.y))
        CV_Error(Error::StsBadArg, "the principal point must be finite");
    if (!m.hasRvl) {
        if (!(std::isfinite(hyperFocal) && hyperFocal > 0))
            CV_Error_(Error::StsBadArg, ("a %s camera needs a finite focal length > 0", m.name));
        rvl_ = kInf;
        hyperFocal_ = hyperFocal;
        return;
    }
    if (!(std::isfinite(rvl) && rvl > 0))
        CV_Error_(Error::StsBadArg, ("r_vl must be finite and > 0 (got %g)", rvl));
    if (m.needsFocal) {
        if (!(std::isfinite(hyperFocal) && hyperFocal > 0))
            CV_Error_(Error::StsBadArg,
                      ("a %s camera needs a finite focal f > 0 (got %g)", m.name, hyperFocal));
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
    const models::ModelParams p = models::modelOps(type).fromNative(native, xi);
    return CameraModel(type, p.R, principalPoint, p.f);
}

CameraModel CameraModel::withRvl(double rvl) const {
    return CameraModel(type_, rvl, principalPoint_, hyperFocal_).withDistortion(distortion_);
}

CameraModel CameraModel::withPrincipalPoint(Point2d principalPoint) const {
    return CameraModel(type_, rvl_, principalPoint, hyperFocal_).withDistortion(distortion_);
}

CameraModel CameraModel::withDistortion(const std::vector<double>& terms) const {
    const models::RadialDistortion radial(terms);  // validates
    if (radial.active() && !models::modelOps(type_).hasRvl)
        CV_Error(Error::StsBadArg, "radial distortion: a perspective camera has no r_vl to keep");
    CameraModel out = *this;
    out.distortion_ = radial.terms();
    out.distortionFold_ = radial.foldRatio();
    return out;
}

//! The camera's warp, from its validated terms and their fold (no search per call).
static models::RadialDistortion warpOf(const std::vector<double>& terms, double fold) {
    return models::RadialDistortion(terms, fold);
}

double CameraModel::undistortRadius(double r) const {
    return warpOf(distortion_, distortionFold_).undistort(r, rvl_);
}

static models::ModelParams paramsOf(double rvl, double f) {
    return models::ModelParams{rvl, f};
}

int CameraModel::mirrorSign() const {
    return models::modelOps(type_).mirrorSign;
}
bool CameraModel::isCatadioptric() const {
    return models::modelOps(type_).catadioptric;
}

double CameraModel::nativeParameter() const {
    return models::modelOps(type_).native(paramsOf(rvl_, hyperFocal_));
}

double CameraModel::xi() const {
    return models::modelOps(type_).xi(paramsOf(rvl_, hyperFocal_));
}

//! The distorted jet of the camera at r (only called with terms).
static models::AlphaJet distortedJetOf(int type, double rvl, double f,
                                       const models::RadialDistortion& warp, double r) {
    models::AlphaJet j;
    models::distortedJet(models::modelOps(type), paramsOf(rvl, f), warp, r, true, j);
    return j;
}

double CameraModel::alpha(double r) const {
    if (!distortion_.empty())
        return distortedJetOf(type_, rvl_, hyperFocal_, warpOf(distortion_, distortionFold_), r)
            .alpha;
    return models::modelOps(type_).alpha(r, paramsOf(rvl_, hyperFocal_));
}
double CameraModel::dAlpha(double r) const {
    if (!distortion_.empty())
        return distortedJetOf(type_, rvl_, hyperFocal_, warpOf(distortion_, distortionFold_), r).d1;
    return models::modelOps(type_).dAlpha(r, paramsOf(rvl_, hyperFocal_));
}
double CameraModel::d2Alpha(double r) const {
    if (!distortion_.empty())
        return distortedJetOf(type_, rvl_, hyperFocal_, warpOf(distortion_, distortionFold_), r).d2;
    return models::modelOps(type_).d2Alpha(r, paramsOf(rvl_, hyperFocal_));
}

// K1 and K2 are evaluated from alpha', alpha'' at r_vl (not the model's Table 5 constants the
// solvers use) so that they check the derivatives; infinite where Table 5 has no finite value.
double CameraModel::K1() const {
    if (!std::isfinite(models::modelOps(type_).K1(paramsOf(rvl_, hyperFocal_)))) return kInf;
    return dAlpha(rvl_);
}

double CameraModel::K2() const {
    if (!std::isfinite(models::modelOps(type_).K1(paramsOf(rvl_, hyperFocal_)))) return kInf;
    return d2Alpha(rvl_) * rvl_;
}

double CameraModel::maxElevation() const {
    const models::ModelOps& m = models::modelOps(type_);
    const double ideal = m.maxElevation(paramsOf(rvl_, hyperFocal_));
    if (distortion_.empty()) return ideal;
    // Beyond the fold of the warp the camera images nothing more.
    const models::RadialDistortion radial = warpOf(distortion_, distortionFold_);
    if (!std::isfinite(radial.foldRatio())) return ideal;
    const double u = radial.undistort(radial.foldRatio() * rvl_, rvl_);
    if (u >= m.maxRadius(paramsOf(rvl_, hyperFocal_))) return ideal;
    return m.elevation(u, paramsOf(rvl_, hyperFocal_));
}

double CameraModel::maxRadius() const {
    if (!distortion_.empty())
        return models::distortedMaxRadius(models::modelOps(type_), paramsOf(rvl_, hyperFocal_),
                                          warpOf(distortion_, distortionFold_));
    return models::modelOps(type_).maxRadius(paramsOf(rvl_, hyperFocal_));
}

// The functions below run per pixel in the renderer and per point in the calibrated fits: each
// looks its model up once.
double CameraModel::elevationFromRadius(double r) const {
    if (!(r >= 0) || !std::isfinite(r)) return std::numeric_limits<double>::quiet_NaN();
    const models::ModelOps& m = models::modelOps(type_);
    const models::ModelParams p = paramsOf(rvl_, hyperFocal_);
    if (!distortion_.empty()) {
        // The ideal model's elevation at r_u(r), inside the distorted domain.
        const double rmax = maxRadius();
        if (r > rmax || (!m.radiusIsClosed && r == rmax))
            return std::numeric_limits<double>::quiet_NaN();
        const double u = undistortRadius(r);
        const double umax = m.maxRadius(p);
        if (u > umax || (!m.radiusIsClosed && u == umax))
            return std::numeric_limits<double>::quiet_NaN();
        return m.elevation(u, p);
    }
    const double rmax = m.maxRadius(p);
    if (r > rmax || (!m.radiusIsClosed && r == rmax))
        return std::numeric_limits<double>::quiet_NaN();
    return m.elevation(r, p);
}

double CameraModel::radiusFromElevation(double phi) const {
    const models::ModelOps& m = models::modelOps(type_);
    const models::ModelParams p = paramsOf(rvl_, hyperFocal_);
    const double pmax = m.maxElevation(p);
    if (!(phi >= 0) || phi > pmax || (!m.radiusIsClosed && phi == pmax))
        return std::numeric_limits<double>::quiet_NaN();
    if (!distortion_.empty())
        return warpOf(distortion_, distortionFold_).distort(m.radius(phi, p), rvl_);
    return m.radius(phi, p);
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
    ray = Vec3d(s * x, s * models::modelOps(type_).mirrorSign * y, std::cos(phi));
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
                    principalPoint_.y + models::modelOps(type_).mirrorSign * r * ray[1] / rho);
    return true;
}

void CameraModel::write(FileStorage& fs) const {
    const models::ModelOps& m = models::modelOps(type_);
    fs << "model" << name();
    if (!m.hasRvl)
        fs << "focal" << hyperFocal_;
    else
        fs << "r_vl" << rvl_;
    fs << "principal_point" << std::vector<double>{principalPoint_.x, principalPoint_.y};
    if (m.hasRvl && m.needsFocal) fs << "hyper_focal" << hyperFocal_;
    if (!distortion_.empty()) fs << "distortion" << distortion_;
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
    const models::ModelOps& m = models::modelOps(type);
    if (!m.hasRvl) {
        *this = CameraModel(type, kInf, Point2d(pp[0], pp[1]), number("focal"));
    } else {
        const double f = m.needsFocal ? number("hyper_focal") : 0.0;
        *this = CameraModel(type, number("r_vl"), Point2d(pp[0], pp[1]), f);
    }
    const FileNode distortionNode = node["distortion"];
    if (!distortionNode.empty()) {
        if (!distortionNode.isSeq())
            CV_Error(Error::StsParseError, "camera model: 'distortion' must be a list [d1, ...]");
        std::vector<double> terms;
        for (const FileNode& t : distortionNode) {
            if (!t.isReal() && !t.isInt())
                CV_Error(Error::StsParseError, "camera model: non-numeric 'distortion' term");
            terms.push_back(static_cast<double>(t));
        }
        *this = withDistortion(terms);
    }
}

}  // namespace omnilines
}  // namespace cv
