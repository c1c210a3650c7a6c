// SPDX-License-Identifier: Apache-2.0
// LineImageDetector::Params: FileStorage read/write and validation.
#include <cmath>
#include <type_traits>

#include "detector/detector_internal.hpp"

namespace cv {
namespace omnilines {

namespace {

//! Calls f(name, field) for every field: one list for read, write and nothing forgotten.
template <class P, class F>
void forEachField(P& p, F&& f) {
    f("blurSigma", p.blurSigma);
    f("cannyLow", p.cannyLow);
    f("cannyHigh", p.cannyHigh);
    f("orientationWindow", p.orientationWindow);
    f("splitAngleDegrees", p.splitAngleDegrees);
    f("minChainLength", p.minChainLength);
    f("maskMargin", p.maskMargin);
    f("darkThreshold", p.darkThreshold);
    f("maskPolarity", p.maskPolarity);
    f("findBorders", p.findBorders);
    f("rejectConcentricChains", p.rejectConcentricChains);
    f("rejectBorderRings", p.rejectBorderRings);
    f("concentricTiltDegrees", p.concentricTiltDegrees);
    f("maxSystematicResidualPx", p.maxSystematicResidualPx);
    f("kappaFraction", p.kappaFraction);
    f("solver", p.solver);
    f("hyperFocal", p.hyperFocal);
    f("ransacIterations", p.ransacIterations);
    f("thresholdPx", p.thresholdPx);
    f("minInliers", p.minInliers);
    f("minExtentDegrees", p.minExtentDegrees);
    f("maxLinesPerChain", p.maxLinesPerChain);
    f("rvlMin", p.rvlMin);
    f("rvlMax", p.rvlMax);
    f("refine", p.refine);
    f("robustScalePx", p.robustScalePx);
    f("refineMaxEvaluations", p.refineMaxEvaluations);
    f("reextract", p.reextract);
    f("mergePieces", p.mergePieces);
    f("seed", p.seed);
    f("workingScale", p.workingScale);
    f("maxWorkingSide", p.maxWorkingSide);
}

void readField(const FileNode& node, double& v) {
    if (!node.isReal() && !node.isInt())
        CV_Error(Error::StsBadArg,
                 "LineImageDetector::Params: '" + node.name() + "' must be a number");
    v = static_cast<double>(node);
}
void readField(const FileNode& node, int& v) {
    if (!node.isInt())
        CV_Error(Error::StsBadArg,
                 "LineImageDetector::Params: '" + node.name() + "' must be an integer");
    v = static_cast<int>(node);
}
void readField(const FileNode& node, bool& v) {
    if (!node.isInt())
        CV_Error(Error::StsBadArg,
                 "LineImageDetector::Params: '" + node.name() + "' must be 0 or 1");
    const int i = static_cast<int>(node);
    if (i != 0 && i != 1)
        CV_Error(Error::StsBadArg,
                 "LineImageDetector::Params: '" + node.name() + "' must be 0 or 1");
    v = i != 0;
}

void require(bool ok, const char* field, const char* rule) {
    if (!ok)
        CV_Error(Error::StsBadArg,
                 std::string("LineImageDetector::Params: ") + field + " must be " + rule);
}

}  // namespace

void LineImageDetector::Params::read(const FileNode& node) {
    if (node.empty()) return;
    if (!node.isMap()) CV_Error(Error::StsBadArg, "LineImageDetector::Params: expected a map");
    Params p = *this;
    forEachField(p, [&](const char* name, auto& field) {
        const FileNode f = node[name];
        if (!f.empty()) readField(f, field);
    });
    p.validate();
    *this = p;
}

void LineImageDetector::Params::write(FileStorage& fs) const {
    forEachField(*this, [&](const char* name, const auto& field) {
        using T = std::decay_t<decltype(field)>;
        if constexpr (std::is_same<T, bool>::value)
            fs << name << static_cast<int>(field);
        else
            fs << name << field;
    });
}

void LineImageDetector::Params::validate() const {
    auto finite = [](double v) { return std::isfinite(v); };
    require(finite(blurSigma) && blurSigma >= 0 && blurSigma <= 10, "blurSigma", "in [0, 10]");
    require(finite(cannyLow) && cannyLow > 0, "cannyLow", "> 0");
    require(finite(cannyHigh) && cannyHigh >= cannyLow, "cannyHigh", ">= cannyLow");
    require(orientationWindow >= 1 && orientationWindow <= 50, "orientationWindow", "in [1, 50]");
    require(finite(splitAngleDegrees) && splitAngleDegrees > 0 && splitAngleDegrees <= 180,
            "splitAngleDegrees", "in (0, 180]");
    require(minChainLength >= 5, "minChainLength", ">= 5");
    require(maskMargin >= 0 && maskMargin <= 100, "maskMargin", "in [0, 100]");
    require(workingScale == 0 || workingScale == 1 || workingScale == 2 || workingScale == 4 ||
                workingScale == 8,
            "workingScale", "0 (automatic), 1, 2, 4 or 8");
    require(maxWorkingSide >= 256 && maxWorkingSide <= 100000, "maxWorkingSide",
            "in [256, 100000]");
    require(finite(darkThreshold) && darkThreshold >= 0 && darkThreshold <= 255, "darkThreshold",
            "in [0, 255]");
    require(maskPolarity >= MASK_POLARITY_AUTO && maskPolarity <= MASK_ZERO_IS_VALID,
            "maskPolarity", "0 (auto), 1 (non-zero is valid) or 2 (zero is valid)");
    require(
        finite(concentricTiltDegrees) && concentricTiltDegrees >= 0 && concentricTiltDegrees < 90,
        "concentricTiltDegrees", "in [0, 90)");
    require(finite(maxSystematicResidualPx) && maxSystematicResidualPx >= 0,
            "maxSystematicResidualPx", ">= 0");
    require(finite(kappaFraction) && kappaFraction > 0 && kappaFraction <= 1, "kappaFraction",
            "in (0, 1]");
    require(solver == SOLVER_3PT || solver == SOLVER_2PT_FIRST || solver == SOLVER_2PT_SECOND,
            "solver", "0 (3pt), 1 (2pt) or 2 (2pt2)");
    require(finite(hyperFocal) && hyperFocal >= 0, "hyperFocal", "finite and >= 0");
    require(ransacIterations >= 1 && ransacIterations <= 100000, "ransacIterations",
            "in [1, 100000]");
    require(finite(thresholdPx) && thresholdPx > 0 && thresholdPx <= 100, "thresholdPx",
            "in (0, 100]");
    require(minInliers >= 3, "minInliers", ">= 3");
    require(finite(minExtentDegrees) && minExtentDegrees >= 0 && minExtentDegrees < 180,
            "minExtentDegrees", "in [0, 180)");
    require(maxLinesPerChain >= 1, "maxLinesPerChain", ">= 1");
    require(finite(rvlMin) && finite(rvlMax) && rvlMin >= 0 && rvlMax >= 0, "rvlMin/rvlMax",
            "finite and >= 0");
    require((rvlMin == 0 && rvlMax == 0) || (rvlMin > 0 && rvlMax > rvlMin), "rvlMin/rvlMax",
            "both 0 (automatic) or 0 < rvlMin < rvlMax");
    require(finite(robustScalePx) && robustScalePx > 0, "robustScalePx", "> 0");
    require(refineMaxEvaluations >= 1, "refineMaxEvaluations", ">= 1");
}

}  // namespace omnilines
}  // namespace cv
