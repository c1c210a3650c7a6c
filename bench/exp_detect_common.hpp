// SPDX-License-Identifier: Apache-2.0
// Shared pieces of the detector experiments (exp_detect_*.cpp): matching detected line-images
// to the ground truth of a rendered image, statistics, CSV output and argument parsing, and the
// sample images of ../shared/data/real with the circle of their masks.
#ifndef OMNILINES_BENCH_EXP_DETECT_COMMON_HPP
#define OMNILINES_BENCH_EXP_DETECT_COMMON_HPP

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace detect_exp {

using namespace cv::omnilines;

/** Nearest ground-truth lines of a pixel: the truth polylines (points <= 0.5 px apart) in a
    grid of 4 px cells. */
class TruthIndex {
  public:
    explicit TruthIndex(const SyntheticImage& img) : cols_(img.imageSize.width / kCell + 3) {
        for (size_t l = 0; l < img.lines.size(); ++l)
            for (const std::vector<cv::Point2d>& poly : img.lines[l].imagePolylines)
                for (size_t i = 1; i < poly.size(); ++i) {
                    const cv::Point2d m = 0.5 * (poly[i - 1] + poly[i]);
                    grid_[key(m.y) * cols_ + key(m.x)].push_back(
                        Segment{poly[i - 1], poly[i], static_cast<int>(l)});
                }
    }

    //! The truth lines within @p radius pixels of @p p.
    void near(cv::Point2d p, double radius, std::set<int>& out) const {
        out.clear();
        const int cx = key(p.x), cy = key(p.y);
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const auto it = grid_.find((cy + dy) * cols_ + cx + dx);
                if (it == grid_.end()) continue;
                for (const Segment& s : it->second)
                    if (distance(p, s) < radius) out.insert(s.line);
            }
    }

  private:
    static const int kCell = 4;
    struct Segment {
        cv::Point2d a, b;
        int line;
    };
    int key(double v) const { return static_cast<int>(std::floor(v / kCell)) + 1; }
    static double distance(cv::Point2d p, const Segment& s) {
        const cv::Point2d d = s.b - s.a;
        const double len2 = d.dot(d);
        const double t = len2 > 0 ? std::max(0.0, std::min(1.0, (p - s.a).dot(d) / len2)) : 0;
        return cv::norm(p - (s.a + t * d));
    }
    int cols_;
    std::map<int, std::vector<Segment> > grid_;
};

//! How one detection compares with the ground truth of its image.
struct Evaluation {
    double rvlRelativeError = 0;  //!< r_vl / true - 1 (NaN if nothing was found)
    int detected = 0;             //!< line-images returned
    int correct = 0;              //!< of them, lying on one truth plane (>= 70 % of inliers)
    std::vector<double> angles;   //!< normal error of each correct one, degrees
    int longCurved = 0;           //!< truth lines long and curved inside the field of view
    int found = 0;                //!< of them, with a correct detection on them
    int foundAccurate = 0;        //!< of them, with a correct detection within 1 deg
};

/** The truth lines that are long and curved inside the field of view shrunk by @p margin
    pixels (and the image frame): the criteria of SyntheticImage::longCurvedLines (>= 100 px
    long, >= 5 px from the chord of a visible piece) applied to the part of each line farther
    than @p margin from the border of the field of view. The detector ignores edges within its
    mask margin of that border by design (the rim of the image circle must never vote). */
inline std::vector<int> longCurvedInside(const SyntheticImage& truth, int margin) {
    cv::Mat inside;
    cv::erode(
        truth.fieldOfViewMask, inside,
        cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * margin + 1, 2 * margin + 1)),
        cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    auto in = [&](cv::Point2d p) {
        const int x = cvRound(p.x), y = cvRound(p.y);
        return x >= 0 && y >= 0 && x < inside.cols && y < inside.rows && inside.at<uchar>(y, x);
    };
    auto deviation = [](const std::vector<cv::Point2d>& piece) {
        if (piece.size() < 3) return 0.0;
        const cv::Point2d a = piece.front(), d = piece.back() - piece.front();
        const double len = cv::norm(d);
        double worst = 0;
        for (const cv::Point2d& p : piece) {
            const cv::Point2d q = p - a;
            worst = std::max(worst, len > 0 ? std::abs(q.x * d.y - q.y * d.x) / len : cv::norm(q));
        }
        return worst;
    };
    std::vector<int> out;
    for (size_t l = 0; l < truth.lines.size(); ++l) {
        double length = 0, dev = 0;
        for (const std::vector<cv::Point2d>& poly : truth.lines[l].imagePolylines) {
            std::vector<cv::Point2d> piece;
            for (size_t i = 0; i <= poly.size(); ++i) {
                if (i < poly.size() && in(poly[i])) {
                    if (!piece.empty()) length += cv::norm(poly[i] - piece.back());
                    piece.push_back(poly[i]);
                    continue;
                }
                dev = std::max(dev, deviation(piece));
                piece.clear();
            }
        }
        if (length >= 100 && dev >= 5) out.push_back(static_cast<int>(l));
    }
    return out;
}

/** Truth lines on one plane through the viewpoint are one line-image (collinear segments of a
    band cut by a door, or lines whose planes differ by less than @p degrees): a group index per
    truth line. */
inline std::vector<int> planeGroups(const SyntheticImage& truth, double degrees) {
    const double c = std::cos(degrees * CV_PI / 180);
    std::vector<int> group(truth.lines.size(), -1);
    int groups = 0;
    for (size_t i = 0; i < truth.lines.size(); ++i) {
        if (group[i] >= 0) continue;
        group[i] = groups;
        for (size_t j = i + 1; j < truth.lines.size(); ++j)
            if (group[j] < 0 && std::abs(truth.lines[i].normal.dot(truth.lines[j].normal)) > c)
                group[j] = groups;
        ++groups;
    }
    return group;
}

/** A detected line-image is correct when at least 70 % of (up to 100 of) its inliers are within
    1.5 px of the image of one truth plane (its truth lines, grouped by planeGroups() with
    0.25 deg); its normal error is the angle to the normal of the truth line it covers most. A
    long, curved truth line (longCurvedInside() with an 8 px margin) is found when a correct
    detection of its plane has at least 10 of those inliers on it. */
inline Evaluation evaluate(const SyntheticImage& truth, const DetectionResult& res) {
    Evaluation e;
    e.rvlRelativeError = res.found() ? res.rvl / truth.rvl() - 1 : std::nan("");
    e.detected = static_cast<int>(res.lines.size());
    const TruthIndex index(truth);
    const std::vector<int> group = planeGroups(truth, 0.25);
    std::map<int, double> bestAngle;  // truth line -> smallest angle of a detection on it
    std::set<int> near, nearGroups;
    for (const DetectedLineImage& d : res.lines) {
        std::map<int, int> lineVotes, groupVotes;
        const size_t stride = std::max<size_t>(1, d.inliers.size() / 100);
        int samples = 0;
        for (size_t i = 0; i < d.inliers.size(); i += stride) {
            ++samples;
            index.near(cv::Point2d(d.inliers[i]), 1.5, near);
            nearGroups.clear();
            for (int l : near) {
                ++lineVotes[l];
                nearGroups.insert(group[l]);
            }
            for (int g : nearGroups) ++groupVotes[g];
        }
        int best = -1, bestVotes = 0;
        for (const auto& kv : groupVotes)
            if (kv.second > bestVotes) {
                best = kv.first;
                bestVotes = kv.second;
            }
        if (best < 0 || bestVotes < 0.7 * samples) continue;
        ++e.correct;
        int main = -1, mainVotes = 0;
        for (const auto& kv : lineVotes)
            if (group[kv.first] == best && kv.second > mainVotes) {
                main = kv.first;
                mainVotes = kv.second;
            }
        const double c = std::min(1.0, std::abs(d.normal.dot(truth.lines[main].normal)));
        const double angle = std::acos(c) * 180 / CV_PI;
        e.angles.push_back(angle);
        for (const auto& kv : lineVotes) {
            if (group[kv.first] != best || kv.second < std::min(10, samples / 2)) continue;
            const double cl = std::min(1.0, std::abs(d.normal.dot(truth.lines[kv.first].normal)));
            const double al = std::acos(cl) * 180 / CV_PI;
            auto it = bestAngle.find(kv.first);
            if (it == bestAngle.end() || al < it->second) bestAngle[kv.first] = al;
        }
    }
    for (int l : longCurvedInside(truth, 8)) {
        ++e.longCurved;
        const auto it = bestAngle.find(l);
        if (it == bestAngle.end()) continue;
        ++e.found;
        if (it->second < 1.0) ++e.foundAccurate;
    }
    return e;
}

//! One sample image of ../shared/data/real (its README's table).
struct RealImage {
    const char* name;  // file name without extension
    int model;
    const char* group;  // one camera and lens setting
};

//! The images of ../shared/data/real, grouped by camera (one camera and lens setting).
const RealImage kRealImages[] = {
    {"paracat_1024x768_01", MODEL_PARA, "paracatadioptric 1024x768"},
    {"paracat_1024x768_02", MODEL_PARA, "paracatadioptric 1024x768"},
    {"hypercat_1280x1024_01", MODEL_HYPER, "hypercatadioptric 1280x1024"},
    {"hypercat_1280x1024_02", MODEL_HYPER, "hypercatadioptric 1280x1024"},
    {"hypercat_1280x1024_03", MODEL_HYPER, "hypercatadioptric 1280x1024"},
    {"fisheyeEquiangular_1024x768_01", MODEL_EQUIANGULAR, "equiangular fisheye 1024x768"},
    {"fisheyeEquiangular_1024x768_02", MODEL_EQUIANGULAR, "equiangular fisheye 1024x768"},
    {"fisheyeEquiangular_1024x768_03", MODEL_EQUIANGULAR, "equiangular fisheye 1024x768"},
    {"fisheyeEquiangular_1024x768_04", MODEL_EQUIANGULAR, "equiangular fisheye 1024x768"},
    {"fisheyeEquiangular_1024x768_05", MODEL_EQUIANGULAR, "equiangular fisheye 1024x576"},
    {"fisheyeEquisolid_1024x768", MODEL_EQUISOLID, "equisolid drawing"},
    {"fisheyeOrtho_1024x768", MODEL_ORTHOGRAPHIC, "orthographic drawing"},
};

inline bool exists(const std::string& path) {
    return std::ifstream(path).good();
}

/** Centre of the circle fitted (algebraic least squares) to the outer border of the valid area:
    the points of the largest contour that are not on the image frame. */
inline bool maskCircleCentre(const cv::Mat& mask, cv::Point2d& centre, double& radius) {
    std::vector<std::vector<cv::Point> > contours;
    cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    if (contours.empty()) return false;
    size_t best = 0;
    for (size_t i = 1; i < contours.size(); ++i)
        if (cv::contourArea(contours[i]) > cv::contourArea(contours[best])) best = i;
    cv::Mat A(0, 3, CV_64F), b(0, 1, CV_64F);
    for (const cv::Point& p : contours[best]) {
        if (p.x <= 1 || p.y <= 1 || p.x >= mask.cols - 2 || p.y >= mask.rows - 2) continue;
        const double row[3] = {double(p.x), double(p.y), 1.0};
        A.push_back(cv::Mat(1, 3, CV_64F, const_cast<double*>(row)).clone());
        b.push_back(-(double(p.x) * p.x + double(p.y) * p.y));
    }
    if (A.rows < 10) return false;
    cv::Mat sol;
    if (!cv::solve(A, b, sol, cv::DECOMP_SVD)) return false;
    centre = cv::Point2d(-sol.at<double>(0) / 2, -sol.at<double>(1) / 2);
    radius = std::sqrt(centre.dot(centre) - sol.at<double>(2));
    return std::isfinite(radius);
}

/** The valid area of a .pbm mask of ../shared/data/real: PBM 1 is black, and these masks mark
    the valid area in black, so it is inverted (255 = valid). Empty if @p path cannot be read. */
inline cv::Mat readRealMask(const std::string& path) {
    const cv::Mat m = cv::imread(path, cv::IMREAD_GRAYSCALE);
    return m.empty() ? m : cv::Mat(255 - m);
}

inline double median(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }),
            v.end());
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

inline double mean(const std::vector<double>& v) {
    double s = 0;
    int n = 0;
    for (double x : v)
        if (std::isfinite(x)) {
            s += x;
            ++n;
        }
    return n ? s / n : std::nan("");
}

inline std::vector<double> absolute(std::vector<double> v) {
    for (double& x : v) x = std::abs(x);
    return v;
}

//! Milliseconds since an arbitrary origin.
inline double nowMs() {
    return cv::getTickCount() * 1000.0 / cv::getTickFrequency();
}

//! "--name value" arguments; flags without a value map to "1".
class Args {
  public:
    Args(int argc, char** argv) {
        for (int i = 1; i < argc; ++i) {
            std::string a = argv[i];
            if (a.rfind("--", 0) != 0) {
                std::fprintf(stderr, "unexpected argument '%s'\n", argv[i]);
                std::exit(2);
            }
            a = a.substr(2);
            if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0)
                values_[a] = argv[++i];
            else
                values_[a] = "1";
        }
    }
    std::string get(const std::string& k, const std::string& def) const {
        const auto it = values_.find(k);
        return it == values_.end() ? def : it->second;
    }
    int getInt(const std::string& k, int def) const {
        return std::atoi(get(k, std::to_string(def)).c_str());
    }
    bool has(const std::string& k) const { return values_.count(k) > 0; }

  private:
    std::map<std::string, std::string> values_;
};

//! "3pt,2pt,2pt2" as MinimalSolverType values; exits with code 2 on an unknown name.
inline std::vector<int> parseSolvers(const std::string& list) {
    std::vector<int> out;
    std::stringstream ss(list);
    std::string s;
    while (std::getline(ss, s, ',')) {
        if (s == "3pt")
            out.push_back(SOLVER_3PT);
        else if (s == "2pt")
            out.push_back(SOLVER_2PT_FIRST);
        else if (s == "2pt2")
            out.push_back(SOLVER_2PT_SECOND);
        else {
            std::fprintf(stderr, "unknown solver '%s' (3pt, 2pt, 2pt2)\n", s.c_str());
            std::exit(2);
        }
    }
    if (out.empty()) {
        std::fprintf(stderr, "--solvers names no solver\n");
        std::exit(2);
    }
    return out;
}

//! The short name of a MinimalSolverType, as parseSolvers() reads it.
inline const char* solverName(int s) {
    return s == SOLVER_3PT ? "3pt" : s == SOLVER_2PT_FIRST ? "2pt" : "2pt2";
}

//! LineImageDetector with default settings but the solver and the hyper focal, principal point
//! given; the time it took in @p ms.
inline DetectionResult detectTimed(const cv::Mat& image, int model, cv::Point2d principalPoint,
                                   int solver, double hyperFocal, double* ms) {
    LineImageDetector::Params p;
    p.solver = solver;
    p.hyperFocal = hyperFocal;
    const cv::Ptr<LineImageDetector> det = LineImageDetector::create(p);
    DetectionResult res;
    const double t0 = nowMs();
    det->detect(image, model, principalPoint, res);
    *ms = nowMs() - t0;
    return res;
}

//! The detection models of the experiments, in the order of the tables.
inline std::vector<int> detectionModels() {
    return {MODEL_PARA,          MODEL_HYPER,        MODEL_EQUIANGULAR,
            MODEL_STEREOGRAPHIC, MODEL_ORTHOGRAPHIC, MODEL_EQUISOLID};
}

//! The hyper focal of the experiments: f = r_vl (xi = cos 45 deg = 0.707).
inline double experimentHyperFocal(double rvl) {
    return rvl;
}

//! Image @p i of a set of @p model: alternately corridor and vertical views, perturbed by 8 deg
//! and 0.4 m, seeded by (model, i); 105 deg at most from the axis (orthographic: its limit).
inline SyntheticImage perturbedCorridorImage(const CameraModel& camera, cv::Size size, int model,
                                             int i) {
    const Scene scene = Scene::corridor();
    const uint64 seed = 7919ull * static_cast<uint64>(model) + static_cast<uint64>(i) + 1;
    const int view = i % 2 ? VIEW_VERTICAL : VIEW_CORRIDOR;
    const CameraPose pose = presetPose(scene, view).perturbed(scene, 8.0, 0.4, seed);
    RenderParams rp;
    rp.maxElevationDegrees = model == MODEL_ORTHOGRAPHIC ? 0 : 105;
    rp.noiseSeed = seed;
    rp.adaptive = true;
    return renderSyntheticImage(camera, size, scene, pose, rp);
}

}  // namespace detect_exp

#endif
