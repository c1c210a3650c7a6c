// SPDX-License-Identifier: Apache-2.0
// File formats of the model exports: cv::omnidir and cv::fisheye (FileStorage), Kalibr
// camchain YAML, COLMAP cameras.txt.
#include <cstdio>
#include <string>

#include "opencv2/omnilines/export_models.hpp"

namespace cv {
namespace omnilines {

namespace {

std::string number(double v) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.12g", v);
    return buf;
}

std::string frameNote(bool yNegated, double fy) {
    if (yNegated)
        return "the omnilines camera frame with y negated, (x, y, z) -> (x, -y, z): the mirror "
               "image of a catadioptric camera with positive focal lengths";
    if (fy < 0)
        return "the omnilines camera frame (x right, y down, z along the axis); fy < 0 mirrors "
               "the catadioptric image";
    return "the omnilines camera frame (x right, y down, z along the axis)";
}

//! '#' comment lines shared by the text formats.
std::string coverageComments(const std::string& what, const std::string& sourceModel,
                             double maxElevation, double maxError, double rmsError, bool exact,
                             bool yNegated, double fy, double droppedSkew) {
    std::string s;
    s += "# " + what + " exported by omnicalib (cv::omnilines) from a " + sourceModel +
         " calibration\n";
    s += "# covered field of view: " + number(2 * maxElevation * 180 / CV_PI) +
         " deg (rays up to " + number(maxElevation * 180 / CV_PI) + " deg from the axis)\n";
    if (exact)
        s += "# the model is exact for this camera\n";
    else
        s += "# not exact: largest error " + number(maxError) + " px, RMS " + number(rmsError) +
             " px over that field of view (measured)\n";
    if (droppedSkew != 0)
        s += "# the camera's skew " + number(droppedSkew) +
             " px cannot be held by this format: left out (it is in the error above)\n";
    s += "# camera frame: " + frameNote(yNegated, fy) + "\n";
    return s;
}

void writeCoverage(FileStorage& fs, const std::string& sourceModel, double maxElevation,
                   double maxError, double rmsError, bool exact, bool yNegated, double fy) {
    fs << "source_model" << sourceModel;
    fs << "covered_fov_deg" << 2 * maxElevation * 180 / CV_PI;
    fs << "max_error_px" << maxError;
    fs << "rms_error_px" << rmsError;
    fs << "exact" << static_cast<int>(exact);
    fs << "frame" << frameNote(yNegated, fy);
}

void checkSize(Size imageSize) {
    if (imageSize.width < 1 || imageSize.height < 1)
        CV_Error(Error::StsBadArg, "the image size must be positive");
}

void checkNoSkew(const Matx33d& k, const char* format) {
    if (k(0, 1) != 0)
        CV_Error_(Error::StsBadArg,
                  ("%s has no skew: fit the model with keepSkew = false", format));
}

//! A Kalibr camchain of one camera: the coverage comments, then cam0 with the intrinsics
//! `leadingIntrinsics` fx fy cx cy (Kalibr's omni model puts xi first) and four distortion terms.
template <class Model>
std::string kalibrCamchain(const Model& model, Size imageSize, const std::string& sourceModel,
                           const std::string& kalibrName, const std::string& cameraModel,
                           const std::string& leadingIntrinsics,
                           const std::string& distortionModel) {
    checkSize(imageSize);
    const Matx33d& k = model.K;
    checkNoSkew(k, ("Kalibr's " + cameraModel + " model").c_str());
    std::string s = coverageComments("Kalibr camchain (" + kalibrName + ")", sourceModel,
                                     model.maxElevation, model.maxError, model.rmsError,
                                     model.exact, model.yNegated, k(1, 1), model.droppedSkew);
    s += "cam0:\n";
    s += "  camera_model: " + cameraModel + "\n";
    s += "  intrinsics: [" + leadingIntrinsics + number(k(0, 0)) + ", " + number(k(1, 1)) + ", " +
         number(k(0, 2)) + ", " + number(k(1, 2)) + "]\n";
    s += "  distortion_model: " + distortionModel + "\n";
    s += "  distortion_coeffs: [" + number(model.D[0]) + ", " + number(model.D[1]) + ", " +
         number(model.D[2]) + ", " + number(model.D[3]) + "]\n";
    s += "  resolution: [" + std::to_string(imageSize.width) + ", " +
         std::to_string(imageSize.height) + "]\n";
    s += "  cam_overlaps: []\n";
    s += "  rostopic: /cam0/image_raw\n";
    return s;
}

}  // namespace

void writeOpenCVOmnidir(FileStorage& fs, const MeiModel& model, Size imageSize,
                        const std::string& sourceModel) {
    checkSize(imageSize);
    fs << "camera_matrix" << Mat(model.K);
    fs << "distortion_coefficients" << Mat(Matx14d(model.D[0], model.D[1], model.D[2], model.D[3]));
    fs << "xi" << model.xi;
    fs << "image_width" << imageSize.width << "image_height" << imageSize.height;
    writeCoverage(fs, sourceModel, model.maxElevation, model.maxError, model.rmsError, model.exact,
                  model.yNegated, model.K(1, 1));
}

void writeOpenCVFisheye(FileStorage& fs, const KannalaBrandtModel& model, Size imageSize,
                        const std::string& sourceModel) {
    checkSize(imageSize);
    fs << "camera_matrix" << Mat(model.K);
    fs << "alpha" << model.alpha();
    fs << "distortion_coefficients" << Mat(Matx14d(model.D[0], model.D[1], model.D[2], model.D[3]));
    fs << "image_width" << imageSize.width << "image_height" << imageSize.height;
    writeCoverage(fs, sourceModel, model.maxElevation, model.maxError, model.rmsError, model.exact,
                  model.yNegated, model.K(1, 1));
}

std::string kalibrOmniCamchain(const MeiModel& model, Size imageSize,
                               const std::string& sourceModel) {
    return kalibrCamchain(model, imageSize, sourceModel, "omni-radtan", "omni",
                          number(model.xi) + ", ", "radtan");
}

std::string kalibrEquidistantCamchain(const KannalaBrandtModel& model, Size imageSize,
                                      const std::string& sourceModel) {
    return kalibrCamchain(model, imageSize, sourceModel, "pinhole-equi", "pinhole", "",
                          "equidistant");
}

std::string colmapCamerasTxt(const KannalaBrandtModel& model, Size imageSize,
                             const std::string& sourceModel, int cameraId) {
    checkSize(imageSize);
    if (cameraId < 1) CV_Error(Error::StsBadArg, "COLMAP camera ids start at 1");
    const Matx33d& k = model.K;
    checkNoSkew(k, "COLMAP's OPENCV_FISHEYE");
    std::string s = "# Camera list with one line of data per camera:\n";
    s += "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n";
    s += "# Number of cameras: 1\n";
    s += coverageComments("COLMAP OPENCV_FISHEYE camera", sourceModel, model.maxElevation,
                          model.maxError, model.rmsError, model.exact, model.yNegated, k(1, 1),
                          model.droppedSkew);
    s += "# cx, cy are in COLMAP's pixel convention (top-left pixel centre at 0.5, 0.5)\n";
    s += std::to_string(cameraId) + " OPENCV_FISHEYE " + std::to_string(imageSize.width) + " " +
         std::to_string(imageSize.height) + " " + number(k(0, 0)) + " " + number(k(1, 1)) + " " +
         number(k(0, 2) + 0.5) + " " + number(k(1, 2) + 0.5) + " " + number(model.D[0]) + " " +
         number(model.D[1]) + " " + number(model.D[2]) + " " + number(model.D[3]) + "\n";
    return s;
}

}  // namespace omnilines
}  // namespace cv
