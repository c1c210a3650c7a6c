// SPDX-License-Identifier: Apache-2.0
// LineImageDetector: the pipeline of [BC §5, Fig 13] over the stages of detector_*.cpp.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>

#include "detector/detector_internal.hpp"
#include "detector/detector_rvl_consensus.hpp"
#include "numerics/robust_statistics.hpp"

namespace cv {
namespace omnilines {

CameraModel DetectionResult::camera() const {
    if (!(rvl > 0))
        CV_Error(Error::StsBadArg, "DetectionResult::camera: nothing was detected (r_vl is 0)");
    return CameraModel(model, rvl, principalPoint, hyperFocal).withDistortion(distortion);
}

namespace {

using namespace detection;

/** The part of the consensus r_vl's uncertainty that the votes share: the delete-a-group
    jackknife (groupJackknifeSigma()) with the line-images grouped by elevation (four bands of
    the median radius of their inliers, out to the largest) and, separately, by the quadrant of
    their azimuth about the principal point; the root of their mean variance. The first is the
   lens's departure from the ideal model, which differs with elevation; the second the principal
    point's error, which pulls the lines of one side one way. */
double sharedCauseSigma(const EdgeChains& chains, const std::vector<ChainLine>& lines,
                        const std::vector<RvlVote>& votes, const RvlConsensus& consensus,
                        Point2d pp) {
    const int kGroups = 4;
    const size_t n = lines.size();
    std::vector<double> radius(n, 0), azimuth(n, 0);
    double largest = 0;
    std::vector<double> r;
    for (size_t i = 0; i < n; ++i) {
        r.clear();
        double sx = 0, sy = 0;
        for (int k : lines[i].inliers) {
            const double dx = chains.x[k] - pp.x, dy = chains.y[k] - pp.y;
            r.push_back(std::hypot(dx, dy));
            sx += dx;
            sy += dy;
        }
        if (r.empty()) continue;
        radius[i] = robust::median(r);
        azimuth[i] = std::atan2(sy, sx);
        largest = std::max(largest, radius[i]);
    }
    if (!(largest > 0)) return 0;
    std::vector<int> band(n), quadrant(n);
    for (size_t i = 0; i < n; ++i) {
        band[i] = std::min(kGroups - 1, static_cast<int>(kGroups * radius[i] / largest));
        quadrant[i] = std::min(kGroups - 1, static_cast<int>(kGroups * (azimuth[i] + models::kPi) /
                                                             (2 * models::kPi)));
    }
    // Each jackknife of four groups is itself uncertain by about 40 % (3 degrees of freedom);
    // their mean variance is steadier than either, and than their maximum.
    const double byBand = groupJackknifeSigma(votes, consensus, band, kGroups);
    const double byQuadrant = groupJackknifeSigma(votes, consensus, quadrant, kGroups);
    return std::sqrt(0.5 * (byBand * byBand + byQuadrant * byQuadrant));
}

using namespace detection;

//! 8-bit single-channel copy of any input image.
/** A 64-bit key of the pixels of an 8-bit single-channel image and its size (FNV-1a over
    8-byte words): equal keys mean, up to a 2^-64 chance, the same image, so its edges can be
    reused (principal-point rounds, model selection detect one image many times). */
uint64 imageKey(const Mat& gray) {
    uint64 h = 1469598103934665603ull;
    const auto mix = [&h](uint64 v) { h = (h ^ v) * 1099511628211ull; };
    mix(static_cast<uint64>(gray.cols) << 32 | static_cast<uint32_t>(gray.rows));
    for (int y = 0; y < gray.rows; ++y) {
        const uchar* row = gray.ptr<uchar>(y);
        int x = 0;
        for (; x + 8 <= gray.cols; x += 8) {
            uint64 v;
            std::memcpy(&v, row + x, 8);
            mix(v);
        }
        for (; x < gray.cols; ++x) mix(row[x]);
    }
    return h == 0 ? 1 : h;
}

/** The working-resolution factor of Params::workingScale for an image of @p size: the given
    one, or the smallest power of two (at most 8) that brings the longer side to
    Params::maxWorkingSide. */
int workingFactor(Size size, const LineImageDetector::Params& p) {
    if (p.workingScale > 0) return p.workingScale;
    int s = 1;
    while (s < 8 && std::max(size.width, size.height) > s * p.maxWorkingSide) s *= 2;
    return s;
}

void toGray8(const Mat& in, Mat& out) {
    Mat src = in;
    if (src.channels() == 3 || src.channels() == 4) {
        Mat g;
        cvtColor(src, g, src.channels() == 3 ? COLOR_BGR2GRAY : COLOR_BGRA2GRAY);
        src = g;
    } else if (src.channels() != 1) {
        CV_Error(Error::StsBadArg, "LineImageDetector: the image must have 1, 3 or 4 channels");
    }
    if (src.depth() == CV_8U) {
        src.copyTo(out);
    } else if (src.depth() == CV_16U) {
        src.convertTo(out, CV_8U, 1.0 / 257);
    } else {
        double lo, hi;
        minMaxLoc(src, &lo, &hi);
        if (!std::isfinite(lo) || !std::isfinite(hi))
            CV_Error(Error::StsBadArg, "LineImageDetector: the image has non-finite values");
        src.convertTo(out, CV_8U, hi > lo ? 255 / (hi - lo) : 1,
                      hi > lo ? -lo * 255 / (hi - lo) : 0);
    }
}

//! The refinement uses at most this many line-images.
const size_t kMaxCalibrationLines = 16;
//! The joint refinement stays within this relative distance of the consensus at least.
const double kRefineWindow = 0.03;
//! Pieces of at least this many points take part in the joining of stage 5.
const int kMinPiecePoints = 12;
//! Edge positions are not known better than this (pixels), whatever a line's residual says.
const double kResidualFloorPx = 0.25;

class LineImageDetectorImpl CV_FINAL : public LineImageDetector {
  public:
    explicit LineImageDetectorImpl(const Params& p) { setParams(p); }

    void detect(InputArray image, int model, Point2d pp, DetectionResult& result,
                InputArray mask) CV_OVERRIDE;
    void detect(InputArray image, const CameraDescription& camera, DetectionResult& result,
                InputArray mask) CV_OVERRIDE;

    void findValidArea(InputArray image, Point2d pp, ValidArea& area, OutputArray valid,
                       InputArray mask) CV_OVERRIDE;

    Params getParams() const CV_OVERRIDE { return params_; }
    void setParams(const Params& p) CV_OVERRIDE {
        p.validate();
        params_ = p;
        edgesKey_ = 0;
    }
    void getValidArea(OutputArray mask) const CV_OVERRIDE { valid_.copyTo(mask); }
    void getEdgeChains(std::vector<std::vector<Point2f> >& chains,
                       std::vector<int>& selected) const CV_OVERRIDE {
        chains.assign(chains_.count(), std::vector<Point2f>());
        for (int c = 0; c < chains_.count(); ++c)
            for (int i = chains_.begin[c]; i < chains_.begin[c + 1]; ++i)
                chains[c].emplace_back(chains_.x[i], chains_.y[i]);
        selected = selectedFlags_;
    }
    void read(const FileNode& fn) CV_OVERRIDE {
        Params p = params_;
        p.read(fn);
        params_ = p;
        edgesKey_ = 0;
    }
    void write(FileStorage& fs) const CV_OVERRIDE {
        writeFormat(fs);
        params_.write(fs);
    }
    String getDefaultName() const CV_OVERRIDE { return "omnilines.LineImageDetector"; }

  private:
    void checkInputs(InputArray image, int model, Point2d pp, InputArray mask);
    void checkImage(const char* caller, InputArray image, Point2d pp, InputArray mask);
    //! detect() on gray_ and userMask_ as they are (the working resolution).
    void detectWorking(int model, Point2d pp, DetectionResult& result);
    //! gray_ and userMask_ brought to the pyramid level of factor @p scale; the point there.
    Point2d toWorkingResolution(int scale, Point2d pp);
    //! A detection on the pyramid level of factor @p scale, in the image's own pixels.
    void toImagePixels(int scale, Point2d pp, Size fullSize, DetectionResult& result);
    //! Stage 1 for gray_, unless the edges of the same pixels are already in edgeBuffers_.
    void edgesOfGray();
    void finishLines(const ModelEval& m, double R, Point2d pp, DetectionResult& result) const;

  public:
    //! Starts the clock of a stage; the previous stage ends here.
    void stage(const char* name) {
        const int64 now = getTickCount();
        if (!times_.empty())
            times_.back().milliseconds = (now - stageStart_) * 1000.0 / getTickFrequency();
        if (name) times_.push_back(StageTime{name, 0.0});
        stageStart_ = now;
    }

    void getStageTimes(std::vector<String>& stages,
                       std::vector<double>& milliseconds) const override {
        stages.clear();
        milliseconds.clear();
        for (const StageTime& t : times_) {
            stages.push_back(t.stage);
            milliseconds.push_back(t.milliseconds);
        }
    }

  private:
    //! Wall time of one stage of the last call.
    struct StageTime {
        const char* stage;
        double milliseconds;
    };
    std::vector<StageTime> times_;
    int64 stageStart_ = 0;
    Params params_;
    models::RadialDistortion distortion_;  //!< of the camera of the current detect() call
    Mat gray_, userMask_, valid_;
    EdgeBuffers edgeBuffers_;
    Mat pyramidBuffer_;
    //! imageKey() of the image whose edges edgeBuffers_ holds; 0 = none.
    uint64 edgesKey_ = 0;
    EdgeChains chains_, unfiltered_;
    std::vector<int> selectedFlags_;
    std::vector<ChainLine> stage1_, final_;
};

void LineImageDetectorImpl::checkInputs(InputArray image, int model, Point2d pp, InputArray mask) {
    if (image.empty()) CV_Error(Error::StsBadArg, "LineImageDetector::detect: empty image");
    if (model < 0 || model >= cameraModelCount())
        CV_Error_(Error::StsBadArg,
                  ("LineImageDetector::detect: unknown camera model id %d", model));
    if (!cameraModelHasRvl(model))
        CV_Error(Error::StsBadArg,
                 "LineImageDetector::detect: the perspective model has no r_vl to estimate");
    if (cameraModelNeedsHyperFocal(model) && !(params_.hyperFocal > 0))
        CV_Error(Error::StsBadArg,
                 "LineImageDetector::detect: the hyper model needs a hyper focal > 0 "
                 "(CameraDescription::hyperFocal or Params::hyperFocal)");
    checkImage("detect", image, pp, mask);
}

void LineImageDetectorImpl::checkImage(const char* caller, InputArray image, Point2d pp,
                                       InputArray mask) {
    if (image.empty()) CV_Error_(Error::StsBadArg, ("LineImageDetector::%s: empty image", caller));
    const Size size = image.size();
    if (!std::isfinite(pp.x) || !std::isfinite(pp.y))
        CV_Error_(Error::StsBadArg,
                  ("LineImageDetector::%s: the principal point is not finite", caller));
    if (pp.x < 0 || pp.y < 0 || pp.x > size.width - 1 || pp.y > size.height - 1)
        CV_Error_(Error::StsBadArg,
                  ("LineImageDetector::%s: the principal point (%g, %g) is outside the "
                   "%dx%d image",
                   caller, pp.x, pp.y, size.width, size.height));
    toGray8(image.getMat(), gray_);
    userMask_.release();
    if (!mask.empty()) {
        if (mask.size() != size)
            CV_Error_(Error::StsBadArg,
                      ("LineImageDetector::%s: the mask is %dx%d, the image %dx%d", caller,
                       mask.size().width, mask.size().height, size.width, size.height));
        toGray8(mask.getMat(), userMask_);
    }
}

void LineImageDetectorImpl::edgesOfGray() {
    const uint64 key = imageKey(gray_);
    if (key == edgesKey_ && edgeBuffers_.edges.size() == gray_.size()) return;
    computeEdges(gray_, params_, edgeBuffers_);
    edgesKey_ = key;
}

void LineImageDetectorImpl::findValidArea(InputArray image, Point2d pp, ValidArea& area,
                                          OutputArray valid, InputArray mask) {
    checkImage("findValidArea", image, pp, mask);
    const Size fullSize = gray_.size();
    const int scale = workingFactor(fullSize, params_);
    const Point2d working = toWorkingResolution(scale, pp);
    edgesOfGray();
    computeValidArea(gray_, edgeBuffers_, userMask_, working, params_, valid_, area);
    if (scale > 1) {
        DetectionResult r;
        r.validArea = area;
        chains_.clear();
        toImagePixels(scale, pp, fullSize, r);
        area = r.validArea;
    }
    if (valid.needed()) valid_.copyTo(valid);
}

void LineImageDetectorImpl::finishLines(const ModelEval& m, double R, Point2d pp,
                                        DetectionResult& result) const {
    PointRays rays;
    for (const ChainLine& l : final_) {
        DetectedLineImage d;
        d.chain = l.chain;
        d.usedForCalibration = selectedFlags_[l.chain] != 0;
        Vec3d n = l.normal;
        // Residual and extent from at most 256 evenly spread inliers.
        std::vector<int> sub;
        const size_t step = std::max<size_t>(1, l.inliers.size() / 256);
        for (size_t i = 0; i < l.inliers.size(); i += step) sub.push_back(l.inliers[i]);
        if (sub.back() != l.inliers.back()) sub.push_back(l.inliers.back());
        computeRays(m, R, chains_.x.data(), chains_.y.data(), sub, pp, rays);
        d.residual = std::max(0.0, rmsDistance(rays, n));

        d.extentDegrees = extentDegrees(rays, n);
        Vec3d own = n;
        d.rvl = fitLineRvlNear(m, chains_.x.data(), chains_.y.data(), l.inliers, pp, R, R / 1.5,
                               R * 1.5, own, 32);
        d.normal = n[2] < 0 ? -n : n;
        for (int g : l.inliers) d.inliers.emplace_back(chains_.x[g], chains_.y[g]);
        result.lines.push_back(std::move(d));
    }
    std::stable_sort(result.lines.begin(), result.lines.end(),
                     [](const DetectedLineImage& a, const DetectedLineImage& b) {
                         return a.inliers.size() > b.inliers.size();
                     });
}

//! Removes the joined candidates that are still shorter than a line-image (minInliers points,
//! minExtentDegrees on their great circle).
void dropShortLines(const EdgeChains& chains, const ModelEval& m, Point2d pp,
                    const LineImageDetector::Params& params, std::vector<ChainLine>& lines) {
    PointRays rays;
    size_t kept = 0;
    for (size_t i = 0; i < lines.size(); ++i) {
        ChainLine& l = lines[i];
        if (static_cast<int>(l.inliers.size()) < params.minInliers) continue;
        computeRays(m, l.rvl, chains.x.data(), chains.y.data(), l.inliers, pp, rays);
        if (extentDegrees(rays, l.normal) < params.minExtentDegrees) continue;
        if (kept != i) lines[kept] = std::move(l);
        ++kept;
    }
    lines.resize(kept);
}

void LineImageDetectorImpl::detect(InputArray image, const CameraDescription& camera,
                                   DetectionResult& result, InputArray mask) {
    camera.validate();
    if (!camera.hasPrincipalPoint())
        CV_Error(Error::StsBadArg,
                 "LineImageDetector::detect: the camera description has no principal point "
                 "(estimatePrincipalPoint() estimates it)");
    // The description's hyper focal and distortion for this call only; Params keep theirs.
    const double kept = params_.hyperFocal;
    if (camera.hyperFocal > 0) params_.hyperFocal = camera.hyperFocal;
    distortion_ = models::RadialDistortion(camera.distortion);
    try {
        detect(image, camera.model, camera.principalPoint, result, mask);
    } catch (...) {
        params_.hyperFocal = kept;
        distortion_ = models::RadialDistortion();
        throw;
    }
    params_.hyperFocal = kept;
    distortion_ = models::RadialDistortion();
}

void LineImageDetectorImpl::detect(InputArray image, int model, Point2d pp, DetectionResult& result,
                                   InputArray mask) {
    times_.clear();
    stage("input");
    checkInputs(image, model, pp, mask);
    const Size fullSize = gray_.size();
    const int scale = workingFactor(fullSize, params_);
    if (scale == 1) {
        detectWorking(model, pp, result);
        return;
    }
    // The settings in pixels (the hyper focal, the r_vl range) are divided by the scale; the
    // thresholds and lengths stay: they are for sharp edges, which the level has.
    const Point2d working = toWorkingResolution(scale, pp);
    const Params given = params_;
    params_.hyperFocal /= scale;
    params_.rvlMin /= scale;
    params_.rvlMax /= scale;
    try {
        detectWorking(model, working, result);
    } catch (...) {
        params_ = given;
        throw;
    }
    params_ = given;
    toImagePixels(scale, pp, fullSize, result);
}

Point2d LineImageDetectorImpl::toWorkingResolution(int scale, Point2d pp) {
    if (scale == 1) return pp;
    // The image halved (cv::pyrDown's 5x5 Gaussian) log2(scale) times, the mask by nearest
    // neighbour, the point in the level's pixel centres.
    for (int f = 1; f < scale; f *= 2) {
        pyrDown(gray_, pyramidBuffer_);
        std::swap(gray_, pyramidBuffer_);
    }
    if (!userMask_.empty()) {
        resize(userMask_, pyramidBuffer_, gray_.size(), 0, 0, INTER_NEAREST);
        std::swap(userMask_, pyramidBuffer_);
    }
    return Point2d(std::min(std::max((pp.x + 0.5) / scale - 0.5, 0.0), gray_.cols - 1.0),
                   std::min(std::max((pp.y + 0.5) / scale - 0.5, 0.0), gray_.rows - 1.0));
}

void LineImageDetectorImpl::toImagePixels(int scale, Point2d pp, Size fullSize,
                                          DetectionResult& result) {
    const double s = scale;
    const auto up = [s](Point2d p) {
        return Point2d((p.x + 0.5) * s - 0.5, (p.y + 0.5) * s - 0.5);
    };
    result.workingScale = s;
    result.imageSize = fullSize;
    result.principalPoint = pp;
    result.hyperFocal = cameraModelNeedsHyperFocal(result.model) ? params_.hyperFocal : 0;
    result.rvl *= s;
    result.rvlMedian *= s;
    result.rvlSigma *= s;
    if (result.rvl > 0) {
        const CameraModel camera(result.model, result.rvl, pp, result.hyperFocal);
        result.nativeParameter = camera.nativeParameter();
        result.xi = camera.xi();
    }
    for (DetectedLineImage& l : result.lines) {
        for (Point2f& q : l.inliers) {
            const Point2d u = up(Point2d(q));
            q = Point2f(static_cast<float>(u.x), static_cast<float>(u.y));
        }
        l.residual *= s;
        l.rvl *= s;
    }
    ValidArea& a = result.validArea;
    a.outerCentre = up(a.outerCentre);
    a.innerCentre = up(a.innerCentre);
    a.outerRadius *= s;
    a.innerRadius *= s;
    a.marginPx *= s;
    resize(valid_, pyramidBuffer_, fullSize, 0, 0, INTER_NEAREST);
    std::swap(valid_, pyramidBuffer_);
    for (size_t i = 0; i < chains_.x.size(); ++i) {
        chains_.x[i] = static_cast<float>((chains_.x[i] + 0.5) * s - 0.5);
        chains_.y[i] = static_cast<float>((chains_.y[i] + 0.5) * s - 0.5);
    }
}

void LineImageDetectorImpl::detectWorking(int model, Point2d pp, DetectionResult& result) {
    result = DetectionResult();
    result.model = model;
    result.imageSize = gray_.size();
    result.principalPoint = pp;
    result.hyperFocal = cameraModelNeedsHyperFocal(model) ? params_.hyperFocal : 0;
    result.distortion = distortion_.terms();

    // Stages 1-3: edges, valid area, edge chains, no circles about the principal point.
    stage("valid area");
    edgesOfGray();
    computeValidArea(gray_, edgeBuffers_, userMask_, pp, params_, valid_, result.validArea);
    stage("edge chains");
    linkEdgeChains(valid_, params_, edgeBuffers_, unfiltered_);
    stage("chain selection");
    chains_.clear();
    for (int c = 0; c < unfiltered_.count(); ++c) {
        if (params_.rejectConcentricChains &&
            isConcentricCircle(unfiltered_, c, pp, 3.0, 20 * models::kPi / 180)) {
            ++result.rejected.concentricChains;
            continue;
        }
        for (int i = unfiltered_.begin[c]; i < unfiltered_.begin[c + 1]; ++i) {
            chains_.x.push_back(unfiltered_.x[i]);
            chains_.y.push_back(unfiltered_.y[i]);
            chains_.dx.push_back(unfiltered_.dx[i]);
            chains_.dy.push_back(unfiltered_.dy[i]);
        }
        chains_.begin.push_back(static_cast<int>(chains_.x.size()));
    }
    result.chainCount = chains_.count();

    // Stage 4: kappa selection.
    std::vector<double> kappa(chains_.count());
    for (int c = 0; c < chains_.count(); ++c) kappa[c] = chainKappa(chains_, c, pp);
    const std::vector<int> selected = selectChainsByKappa(kappa, params_.kappaFraction);
    selectedFlags_.assign(chains_.count(), 0);
    for (int c : selected) selectedFlags_[c] = 1;
    result.selectedChainCount = static_cast<int>(selected.size());

    // Stage 5: RANSAC per chain with the minimal solver, r_vl = median.
    const double halfDiagonal = 0.5 * std::hypot(gray_.cols, gray_.rows);
    const double lo = params_.rvlMin > 0 ? params_.rvlMin : 0.1 * halfDiagonal;
    const double hi = params_.rvlMax > 0 ? params_.rvlMax : 10 * halfDiagonal;
    stage("ransac");
    // Pieces shorter than a line-image are extracted too when they may be joined (a chessboard
    // row is many square edges); only their unions have to be line-images.
    LineImageDetector::Params pieceParams = params_;
    if (params_.mergePieces) {
        pieceParams.minInliers = std::max(kMinPiecePoints, params_.minInliers / 2);
        pieceParams.minExtentDegrees = 0.5 * params_.minExtentDegrees;
    }
    ransacUncalibrated(chains_, selected, ModelEval(model, params_.hyperFocal, distortion_), pp, lo,
                       hi, pieceParams, stage1_);
    // Rejections are counted once per candidate: at the final extraction, which sees every
    // chain again, or here when there is none.
    RejectionCounts stage1Rejected;
    stage("curved");
    markCurvedLines(chains_, ModelEval(model, result.hyperFocal, distortion_), 0, pp, pieceParams,
                    0, stage1_);
    if (params_.rejectBorderRings)
        markBorderRings(chains_, ModelEval(model, result.hyperFocal, distortion_), 0, pp,
                        result.validArea, stage1_);
    countRejected(stage1_, stage1Rejected);
    if (!params_.reextract) {
        result.rejected.concentric += stage1Rejected.concentric;
        result.rejected.curved += stage1Rejected.curved;
    }
    if (stage1_.empty()) return stage(nullptr);
    // r_vl: [BC §5] takes the median of the line-images' own r_vl; here each vote counts as
    // much as its curvature information fixes r_vl, in a robust random-effects mean
    // (detector_rvl_consensus.hpp).
    const ModelEval m(model, result.hyperFocal, distortion_);
    std::vector<RvlVote> votes;
    auto vote = [&]() {
        votes.assign(stage1_.size(), RvlVote());
        for (size_t i = 0; i < stage1_.size(); ++i) {
            votes[i].rvl = stage1_[i].rvl;
            votes[i].sigma = ownRvlSigma(m, stage1_[i].rvl, stage1_[i].normal, chains_,
                                         stage1_[i].inliers, pp, kResidualFloorPx, 128, nullptr);
        }
        return combineRvlVotes(votes);
    };
    // The pieces of one 3D line joined at the provisional r_vl, then the votes again.
    if (params_.mergePieces) {
        stage("join");
        joinPieces(chains_, m, vote().rvl, lo, hi, pp, params_, stage1_);
        dropShortLines(chains_, m, pp, params_, stage1_);
        if (stage1_.empty()) return stage(nullptr);
    }
    stage("votes");
    const RvlConsensus consensus = vote();
    result.rvlMedian = consensus.rvl;
    result.rvlSigma =
        std::max(consensus.sigma, sharedCauseSigma(chains_, stage1_, votes, consensus, pp));
    const double Rmed = consensus.rvl;

    // Stage 6: joint refinement over the line-images that agree with the consensus, at most
    // kMaxCalibrationLines of them, the most informative: more add time, not accuracy.
    std::vector<ChainLine> calib;
    std::vector<double> calibWeight;
    for (size_t i = 0; i < stage1_.size(); ++i) {
        if (!consensus.inlier[i]) {
            ++result.rejected.rvlOutliers;
            continue;
        }
        calib.push_back(stage1_[i]);
        calibWeight.push_back(1 / (votes[i].sigma * votes[i].sigma));
    }
    if (calib.size() > kMaxCalibrationLines) {
        std::vector<size_t> order(calib.size());
        for (size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::stable_sort(order.begin(), order.end(),
                         [&](size_t a, size_t b) { return calibWeight[a] > calibWeight[b]; });
        std::vector<ChainLine> kept;
        for (size_t i = 0; i < kMaxCalibrationLines; ++i) kept.push_back(calib[order[i]]);
        calib.swap(kept);
    }
    result.calibrationLineCount = static_cast<int>(calib.size());
    double R = Rmed;
    stage("refinement");
    if (params_.refine) {
        bool ok = false;
        // The refinement polishes the consensus; it may not leave its confidence interval
        // (4 sigma, at least 3 %): a wrong principal point or a real lens makes every
        // line-image misfit a little, and the misfit always shrinks toward the model's fold, so
        // an unbounded refinement can run far from what the votes say.
        const double window = std::exp(
            std::min(std::log(1.5), std::max(kRefineWindow, 4 * consensus.sigma / consensus.rvl)));
        const double Rref =
            refineJointly(m, Rmed, std::max(lo, Rmed / window), std::min(hi, Rmed * window),
                          chains_, calib, pp, params_, ok);
        // A refinement that leaves the consensus by more than twice its sigma was pulled there
        // by the misfit, not led by the votes: the consensus stands.
        const bool agrees = std::abs(Rref - Rmed) <= 2 * consensus.sigma + 1e-3 * Rmed;
        result.refined = ok && agrees;
        if (result.refined) R = Rref;
    }

    // Re-extraction with the final calibration, over every chain.
    stage("re-extraction");
    if (params_.reextract) {
        std::vector<int> all(chains_.count());
        for (int c = 0; c < chains_.count(); ++c) all[c] = c;
        ransacCalibrated(chains_, all, m, R, pp, params_, final_);
        countRejected(final_, result.rejected);
        if (params_.mergePieces) mergePieces(chains_, m, R, pp, params_, final_);
        markCurvedLines(chains_, m, R, pp, params_, consensus.tau / consensus.rvl, final_);
        if (params_.rejectBorderRings) markBorderRings(chains_, m, R, pp, result.validArea, final_);
        countRejected(final_, result.rejected);
    } else {
        final_ = calib;
    }
    stage("line statistics");
    if (final_.empty()) return stage(nullptr);
    result.rvl = R;
    const CameraModel camera(model, R, pp, result.hyperFocal);
    result.nativeParameter = camera.nativeParameter();
    result.xi = camera.xi();
    finishLines(m, R, pp, result);
    stage(nullptr);
}

}  // namespace

Ptr<LineImageDetector> LineImageDetector::create(const Params& params) {
    return makePtr<LineImageDetectorImpl>(params);
}

}  // namespace omnilines
}  // namespace cv
