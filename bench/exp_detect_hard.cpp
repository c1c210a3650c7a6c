// SPDX-License-Identifier: Apache-2.0
// LineImageDetector on the harder rendered cases of issue 13, item 7: for every model, both
// preset views (axis along the corridor, axis vertical) and two scenes,
//   distractors: the corridor with curved distractors (filled circles and ellipses of many sizes
//                and contrasts, cables; CurvedDistractorParams, density 0.5 per square metre)
//                and noise sigma 4,
//   optics:      the plain corridor with a bright rim band inside the field-of-view circle and,
//                for para and hyper, the camera's dark reflection with its halo (noise sigma 2),
// rendered at 1024 x 768, field of view 210 deg (orthographic: its 180 deg), r_vl from 0.5 to 0.7
// of the half-diagonal over the images of a cell, a perturbed pose per image; detection with the
// principal point given and the valid area found automatically, for each minimal solver. Every
// reported line-image is matched to the ground truth by evaluateLineImages() (precision, recall).
//
// Usage: exp_detect_hard [--images N] [--quick] [--data DIR] [--solvers 3pt,2pt,2pt2]
//                        [--density D] [--threads T] [--overlays DIR]
//   --images N     images per model, view and scene (default 3)
//   --quick        1 image, corridor view only, 3pt only (a smoke run of about 20 s)
//   --overlays DIR also writes, for the first solver, each render with the inliers of the
//                  reported line-images: green true lines, red false positives on a painted
//                  distractor, magenta on an optics edge, yellow on nothing known
// Writes DIR/detect_hard.csv (one row per image and solver) and DIR/detect_hard.md (the summary
// per scene, model and solver, also printed). Rerun with tools/detect_hard.sh.
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "exp_detect_common.hpp"

using namespace detect_exp;

namespace {

const cv::Size kSize(1024, 768);
const cv::Point2d kPrincipalPoint(517.0, 379.5);
enum { SCENE_DISTRACTORS = 0, SCENE_OPTICS = 1 };
//! What the inliers of a false positive lie on (LineImageMatch::distractor).
enum FalsePositiveCause { FP_SHAPE, FP_CABLE, FP_RIM, FP_REFLECTION, FP_OTHER, FP_CAUSES };

FalsePositiveCause causeOf(const SyntheticImage& truth, const LineImageMatch& m) {
    if (m.distractor < 0) return FP_OTHER;
    const std::string& label = truth.distractors[m.distractor].label;
    if (label == "cable") return FP_CABLE;
    if (label == "rim" || label == "fov") return FP_RIM;
    if (label == "reflection" || label == "halo") return FP_REFLECTION;
    return FP_SHAPE;  // circle, ellipse
}
const char* const kSceneNames[] = {"distractors", "optics"};
const char* const kViewNames[] = {"corridor", "vertical"};

struct Row {
    int scene, model, solver, view, image;
    double fraction, rvlTrue, rvl, relErrorPct, ms;
    int reported, truePositives, expected, found;
    int falsePositives[5];       // by cause, FalsePositiveCause
    std::vector<double> angles;  // normal errors of the matched line-images, degrees
};

//! r_vl of image @p image of @p images, as a fraction of the half-diagonal: 0.5 .. 0.7.
double fractionOf(int image, int images) {
    return images == 1 ? 0.6 : 0.5 + 0.2 * image / (images - 1);
}

SyntheticImage renderCase(int scene, int model, int view, int image, int images, double density,
                          double* hyperFocal) {
    const double rvl = rvlForImage(kSize, fractionOf(image, images));
    *hyperFocal = model == MODEL_HYPER ? experimentHyperFocal(rvl) : 0;
    const CameraModel camera(model, rvl, kPrincipalPoint, *hyperFocal);
    const uint64 seed = 7000003ull * static_cast<uint64>(scene + 1) +
                        100003ull * static_cast<uint64>(model) +
                        1009ull * static_cast<uint64>(view) + static_cast<uint64>(image) + 1;
    Scene corridor = Scene::corridor();
    RenderParams rp;
    rp.maxElevationDegrees = model == MODEL_ORTHOGRAPHIC ? 0 : 105;
    rp.noiseSeed = seed;
    if (scene == SCENE_DISTRACTORS) {
        CurvedDistractorParams d;
        d.density = density;
        d.seed = seed;
        corridor.addCurvedDistractors(d);
        rp.noiseSigma = 4;
    } else {
        rp.rimBand = true;
        rp.reflection = camera.isCatadioptric();
    }
    const CameraPose pose = presetPose(corridor, view).perturbed(corridor, 2.0, 0.1, seed);
    return renderSyntheticImage(camera, kSize, corridor, pose, rp);
}

/** The render with the inliers of each reported line-image: green the images of true lines,
    red false positives on a painted distractor, magenta on an optics edge, yellow the others. */
cv::Mat overlay(const SyntheticImage& truth, const DetectionResult& res, const TruthEvaluation& e) {
    cv::Mat out;
    cv::cvtColor(truth.image, out, cv::COLOR_GRAY2BGR);
    for (size_t k = 0; k < res.lines.size(); ++k) {
        const LineImageMatch& m = e.matches[k];
        cv::Scalar colour(0, 220, 255);  // yellow: on nothing known
        if (m.line >= 0) {
            colour = cv::Scalar(0, 200, 0);
        } else if (m.distractor >= 0) {
            const bool painted = truth.distractors[m.distractor].face >= 0;
            colour = painted ? cv::Scalar(0, 0, 255) : cv::Scalar(255, 0, 255);
        }
        for (const cv::Point2f& q : res.lines[k].inliers)
            cv::circle(out, cv::Point(cvRound(q.x), cvRound(q.y)), 1, colour, cv::FILLED);
    }
    return out;
}

Row measure(const SyntheticImage& truth, const DetectionResult& res, double ms,
            TruthEvaluation* evaluation) {
    Row r{};
    r.rvlTrue = truth.rvl();
    r.rvl = res.rvl;
    r.relErrorPct = res.found() ? 100 * (res.rvl / truth.rvl() - 1) : std::nan("");
    r.ms = ms;
    std::vector<cv::Vec3d> normals;
    std::vector<std::vector<cv::Point2f> > inliers;
    for (const DetectedLineImage& d : res.lines) {
        normals.push_back(d.normal);
        inliers.push_back(d.inliers);
    }
    const TruthEvaluation e = evaluateLineImages(truth, normals, inliers);
    *evaluation = e;
    r.reported = static_cast<int>(e.matches.size());
    r.truePositives = e.truePositives;
    r.expected = static_cast<int>(e.expectedLines.size());
    for (uchar f : e.expectedFound) r.found += f ? 1 : 0;
    for (const LineImageMatch& m : e.matches) {
        if (m.line >= 0) {
            r.angles.push_back(m.normalErrorDegrees);
            continue;
        }
        ++r.falsePositives[causeOf(truth, m)];
    }
    return r;
}

std::string percent(double x, int decimals) {
    if (!std::isfinite(x)) return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f %%", decimals, x);
    return buf;
}

//! An absolute r_vl error in per cent, or "failed" for the 1e9 of an image without a result.
std::string errorText(double pct) {
    return pct >= 1e9 ? "failed" : percent(pct, 3);
}

void writeSummary(const std::vector<Row>& rows, const std::vector<int>& solvers, FILE* md) {
    std::fprintf(md,
                 "| scene | model | solver | images | median abs r_vl error | worst abs r_vl "
                 "error | images within 0.5 %% | line-images per image | precision | worst image "
                 "precision | recall | median normal error | false positives on shapes / "
                 "cables / rim / reflection / other | median time |\n"
                 "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (int scene : {SCENE_DISTRACTORS, SCENE_OPTICS})
        for (int model : detectionModels())
            for (int solver : solvers) {
                std::vector<double> err, angles, ms;
                int images = 0, within = 0, reported = 0, tp = 0, expected = 0, found = 0;
                int fp[FP_CAUSES] = {0, 0, 0, 0, 0};
                double worstPrecision = std::nan("");
                for (const Row& r : rows) {
                    if (r.scene != scene || r.model != model || r.solver != solver) continue;
                    ++images;
                    // A failure (nothing found) counts as the worst error.
                    const double e = std::isfinite(r.relErrorPct) ? std::abs(r.relErrorPct) : 1e9;
                    err.push_back(e);
                    within += e <= 0.5;
                    reported += r.reported;
                    tp += r.truePositives;
                    expected += r.expected;
                    found += r.found;
                    for (int c = 0; c < FP_CAUSES; ++c) fp[c] += r.falsePositives[c];
                    angles.insert(angles.end(), r.angles.begin(), r.angles.end());
                    ms.push_back(r.ms);
                    if (r.reported > 0) {
                        const double p = 100.0 * r.truePositives / r.reported;
                        if (!(p >= worstPrecision)) worstPrecision = p;
                    }
                }
                if (!images) continue;
                const double worst = *std::max_element(err.begin(), err.end());
                std::fprintf(md,
                             "| %s | %s | %s | %d | %s | %s | %d/%d | %.1f | %s | %s | %s | "
                             "%.3f deg | %d / %d / %d / %d / %d | %.0f ms |\n",
                             kSceneNames[scene], cameraModelName(model).c_str(), solverName(solver),
                             images, errorText(median(err)).c_str(), errorText(worst).c_str(),
                             within, images, static_cast<double>(reported) / images,
                             percent(reported ? 100.0 * tp / reported : std::nan(""), 1).c_str(),
                             percent(worstPrecision, 1).c_str(),
                             percent(expected ? 100.0 * found / expected : std::nan(""), 1).c_str(),
                             median(angles), fp[FP_SHAPE], fp[FP_CABLE], fp[FP_RIM],
                             fp[FP_REFLECTION], fp[FP_OTHER], median(ms));
            }
}

}  // namespace

int main(int argc, char** argv) {
    const Args args(argc, argv);
    const bool quick = args.has("quick");
    const int images = quick ? 1 : args.getInt("images", 3);
    const std::string dataDir = args.get("data", "doc/data");
    const std::vector<int> solvers =
        parseSolvers(args.get("solvers", quick ? "3pt" : "3pt,2pt,2pt2"));
    const double density = std::atof(args.get("density", "0.5").c_str());
    if (images < 1 || !(density >= 0 && density <= 100)) {
        std::fprintf(stderr, "--images must be >= 1 and --density in [0, 100]\n");
        return 2;
    }
    if (args.has("threads")) cv::setNumThreads(args.getInt("threads", 0));
    const std::string overlayDir = args.get("overlays", "");
    std::vector<int> views{VIEW_CORRIDOR};
    if (!quick) views.push_back(VIEW_VERTICAL);

    const std::string csvPath = dataDir + "/detect_hard.csv", mdPath = dataDir + "/detect_hard.md";
    FILE* csv = std::fopen((csvPath + ".tmp").c_str(), "w");
    if (!csv) {
        std::fprintf(stderr, "cannot write %s\n", csvPath.c_str());
        return 1;
    }
    std::fprintf(csv,
                 "scene,model,solver,view,image,rvl_fraction,rvl_true,rvl,rel_error_pct,reported,"
                 "true_positives,precision_pct,expected,found,recall_pct,median_normal_error_deg,"
                 "fp_shape,fp_cable,fp_rim,fp_reflection,fp_other,ms\n");
    std::vector<Row> rows;
    const int total = 2 * static_cast<int>(detectionModels().size() * views.size()) * images;
    int done = 0;
    const double t0 = nowMs();
    for (int scene : {SCENE_DISTRACTORS, SCENE_OPTICS})
        for (int model : detectionModels())
            for (int view : views)
                for (int image = 0; image < images; ++image) {
                    double hf = 0;
                    const SyntheticImage truth =
                        renderCase(scene, model, view, image, images, density, &hf);
                    for (int solver : solvers) {
                        double ms = 0;
                        const DetectionResult res =
                            detectTimed(truth.image, model, kPrincipalPoint, solver, hf, &ms);
                        TruthEvaluation e;
                        Row r = measure(truth, res, ms, &e);
                        if (!overlayDir.empty() && solver == solvers.front()) {
                            char name[160];
                            std::snprintf(name, sizeof name, "%s/%s_%s_%s_%d.jpg",
                                          overlayDir.c_str(), kSceneNames[scene],
                                          cameraModelName(model).c_str(), kViewNames[view], image);
                            cv::imwrite(name, overlay(truth, res, e),
                                        {cv::IMWRITE_JPEG_QUALITY, 90});
                        }
                        r.scene = scene;
                        r.model = model;
                        r.solver = solver;
                        r.view = view;
                        r.image = image;
                        r.fraction = fractionOf(image, images);
                        std::fprintf(
                            csv,
                            "%s,%s,%s,%s,%d,%.2f,%.3f,%.4f,%.5f,%d,%d,%.2f,%d,%d,%.2f,%.4f,"
                            "%d,%d,%d,%d,%d,%.1f\n",
                            kSceneNames[scene], cameraModelName(model).c_str(), solverName(solver),
                            kViewNames[view], image, r.fraction, r.rvlTrue, r.rvl, r.relErrorPct,
                            r.reported, r.truePositives,
                            r.reported ? 100.0 * r.truePositives / r.reported : std::nan(""),
                            r.expected, r.found,
                            r.expected ? 100.0 * r.found / r.expected : std::nan(""),
                            median(r.angles), r.falsePositives[FP_SHAPE],
                            r.falsePositives[FP_CABLE], r.falsePositives[FP_RIM],
                            r.falsePositives[FP_REFLECTION], r.falsePositives[FP_OTHER], r.ms);
                        rows.push_back(r);
                    }
                    std::fprintf(stderr, "\r%d/%d images", ++done, total);
                }
    std::fprintf(stderr, "\n");
    std::fclose(csv);
    std::rename((csvPath + ".tmp").c_str(), csvPath.c_str());

    FILE* md = std::fopen((mdPath + ".tmp").c_str(), "w");
    if (!md) {
        std::fprintf(stderr, "cannot write %s\n", mdPath.c_str());
        return 1;
    }
    writeSummary(rows, solvers, md);
    std::fprintf(md,
                 "\n%d images (%d per model, view and scene), 1024x768, principal point given; "
                 "precision and recall pooled over the images (evaluateLineImages: >= 80 %% of "
                 "the inliers within 1.5 px of one truth plane's curves and the normal within 2 "
                 "deg); %.0f s in all.\n",
                 total, images, (nowMs() - t0) / 1000);
    std::fclose(md);
    std::rename((mdPath + ".tmp").c_str(), mdPath.c_str());
    FILE* in = std::fopen(mdPath.c_str(), "r");
    for (int ch; in && (ch = std::fgetc(in)) != EOF;) std::putchar(ch);
    if (in) std::fclose(in);
    return 0;
}
