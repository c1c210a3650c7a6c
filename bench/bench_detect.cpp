// SPDX-License-Identifier: Apache-2.0
// Speed of LineImageDetector on 1024 x 768 images: the detection time with one and with two
// threads, next to the time of cv::Canny on the same image in the same run (the detector's
// thresholds, aperture 3, L1 gradient), and the time of each stage. Medians and minima over
// repeated runs. A benchmark, never a test: timings depend on the machine and its load.
//
// Usage: bench_detect [--runs N] [--image PATH --model NAME [--principal-point U,V]
//                     [--hyper-focal F]] [--distortion D1,D2,...]
// With --distortion, the corridors are rendered with those radial distortion terms and detected
// with them known (CameraDescription::distortion: what omnicalib video does in every frame after
// the first); the last table (point estimate, --model auto) is left out.
// Without --image, renders the synthetic corridor (axis along the corridor, r_vl = 0.7 of the
// half-diagonal, field of view 210 deg) for every model. A last table times, on one thread and
// with a new detector per call (as one omnicalib detect runs), a detection with the point given,
// the principal-point estimate (what a plain `omnicalib detect IMAGE` runs) and `--model auto`
// with the point estimated (selectCameraModel).
#include <functional>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines/model_selection.hpp>
#include <opencv2/omnilines/principal_point.hpp>
#include <sstream>

#include "exp_detect_common.hpp"

using namespace detect_exp;

namespace {

struct Timing {
    // median and minimum over the runs, milliseconds
    double canny[2][2], detect[2][2];      // [threads - 1][0 median, 1 minimum]
    std::map<std::string, double> stages;  // one thread, medians
    size_t lines = 0;
};

/** Canny and the detection, alternated run by run so that both see the same machine load
    (the machine may be shared), with one thread and then two. */
Timing measure(const cv::Mat& image, int model, cv::Point2d pp, double hf, int runs,
               const std::vector<double>& distortion) {
    Timing t;
    LineImageDetector::Params p;
    p.hyperFocal = hf;
    const cv::Ptr<LineImageDetector> det = LineImageDetector::create(p);
    CameraDescription camera(model, pp, true, hf);
    camera.distortion = distortion;
    DetectionResult res;
    const auto detectOnce = [&]() {
        if (distortion.empty())
            det->detect(image, model, pp, res);
        else
            det->detect(image, camera, res);
    };
    cv::Mat edges;
    for (int threads : {1, 2}) {
        cv::setNumThreads(threads);
        // Warm up (allocations, thread pool).
        cv::Canny(image, edges, p.cannyLow, p.cannyHigh);
        detectOnce();
        std::vector<double> c, d;
        std::map<std::string, std::vector<double> > stages;
        for (int i = 0; i < runs; ++i) {
            double t0 = nowMs();
            cv::Canny(image, edges, p.cannyLow, p.cannyHigh);
            c.push_back(nowMs() - t0);
            t0 = nowMs();
            detectOnce();
            d.push_back(nowMs() - t0);
            if (threads == 1) {
                std::vector<cv::String> names;
                std::vector<double> ms;
                det->getStageTimes(names, ms);
                for (size_t k = 0; k < names.size(); ++k) stages[names[k]].push_back(ms[k]);
            }
        }
        t.canny[threads - 1][0] = median(c);
        t.canny[threads - 1][1] = *std::min_element(c.begin(), c.end());
        t.detect[threads - 1][0] = median(d);
        t.detect[threads - 1][1] = *std::min_element(d.begin(), d.end());
        for (const auto& kv : stages) t.stages[kv.first] = median(kv.second);
    }
    t.lines = res.lines.size();
    return t;
}

//! One-thread medians (ms) of a fresh detection with the point given, the estimate, --model auto.
struct DefaultTiming {
    double given = 0, estimate = 0, automatic = 0;
};

DefaultTiming measureDefaults(const cv::Mat& image, int model, cv::Point2d pp, double hf,
                              int runs) {
    cv::setNumThreads(1);
    LineImageDetector::Params p;
    p.hyperFocal = hf;
    std::vector<double> g, e, a;
    for (int i = 0; i < runs; ++i) {
        DetectionResult res;
        PrincipalPointEstimate est;
        ModelSelection sel;
        double t0 = nowMs();
        LineImageDetector::create(p)->detect(image, model, pp, res);
        g.push_back(nowMs() - t0);
        t0 = nowMs();
        estimatePrincipalPoint(LineImageDetector::create(p), image, model, res, est);
        e.push_back(nowMs() - t0);
        ModelSelectionParams sp;
        sp.estimatePrincipalPoint = true;
        t0 = nowMs();
        selectCameraModel(LineImageDetector::create(p), image, sp, res, sel, est);
        a.push_back(nowMs() - t0);
    }
    return DefaultTiming{median(g), median(e), median(a)};
}

void print(const std::string& what, const Timing& t) {
    std::printf(
        "| %s | %.2f (%.2f) | %.2f (%.2f) | %.1f (%.1f) | %.1f (%.1f) | %.1fx (%.1fx) | "
        "%.1fx (%.1fx) | %zu |\n",
        what.c_str(), t.canny[0][0], t.canny[0][1], t.canny[1][0], t.canny[1][1], t.detect[0][0],
        t.detect[0][1], t.detect[1][0], t.detect[1][1], t.detect[0][0] / t.canny[0][0],
        t.detect[0][1] / t.canny[0][1], t.detect[1][0] / t.canny[0][0],
        t.detect[1][1] / t.canny[0][1], t.lines);
}

}  // namespace

int main(int argc, char** argv) {
    const Args args(argc, argv);
    const int runs = args.getInt("runs", 15);
    std::printf(
        "Median (minimum) over %d runs, milliseconds; cv::Canny(image, edges, %g, %g), "
        "aperture 3, L1 gradient.\n\n",
        runs, LineImageDetector::Params().cannyLow, LineImageDetector::Params().cannyHigh);
    std::printf(
        "| image | Canny 1 thread | Canny 2 threads | detect 1 thread | detect 2 threads "
        "| detect 1 thread / Canny 1 thread | detect 2 threads / Canny 1 thread | "
        "line-images |\n|---|---|---|---|---|---|---|---|\n");
    std::vector<std::pair<std::string, Timing> > all;
    std::vector<DefaultTiming> defaults;
    const int defaultRuns = std::max(3, runs / 5);
    std::vector<double> distortion;
    if (args.has("distortion")) {
        std::stringstream list(args.get("distortion", ""));
        for (std::string item; std::getline(list, item, ',');)
            distortion.push_back(std::stod(item));
    }
    if (args.has("image")) {
        const cv::Mat img = cv::imread(args.get("image", ""), cv::IMREAD_GRAYSCALE);
        if (img.empty()) {
            std::fprintf(stderr, "cannot read the image\n");
            return 2;
        }
        const int model = cameraModelFromName(args.get("model", "equiangular"));
        cv::Point2d pp((img.cols - 1) / 2.0, (img.rows - 1) / 2.0);
        if (args.has("principal-point"))
            std::sscanf(args.get("principal-point", "").c_str(), "%lf,%lf", &pp.x, &pp.y);
        const double hf = std::atof(args.get("hyper-focal", "0").c_str());
        const std::string path = args.get("image", "");
        const size_t slash = path.find_last_of('/');
        all.emplace_back(slash == std::string::npos ? path : path.substr(slash + 1),
                         measure(img, model, pp, hf, runs, distortion));
        print(all.back().first, all.back().second);
        if (distortion.empty())
            defaults.push_back(measureDefaults(img, model, pp, hf, defaultRuns));
    } else {
        const cv::Size size(1024, 768);
        const cv::Point2d pp(511.5, 383.5);
        const Scene scene = Scene::corridor();
        for (int model : detectionModels()) {
            const double rvl = rvlForImage(size, 0.7);
            const double hf = model == MODEL_HYPER ? experimentHyperFocal(rvl) : 0;
            RenderParams rp;
            rp.maxElevationDegrees = model == MODEL_ORTHOGRAPHIC ? 0 : 105;
            const SyntheticImage img =
                renderSyntheticImage(CameraModel(model, rvl, pp, hf).withDistortion(distortion),
                                     size, scene, presetPose(scene, VIEW_CORRIDOR), rp);
            all.emplace_back(cameraModelName(model) + " (rendered)",
                             measure(img.image, model, pp, hf, runs, distortion));
            print(all.back().first, all.back().second);
            if (distortion.empty())
                defaults.push_back(measureDefaults(img.image, model, pp, hf, defaultRuns));
            std::fflush(stdout);
        }
    }
    // Stage times, one thread.
    std::printf("\n| image |");
    for (const auto& kv : all.front().second.stages) std::printf(" %s |", kv.first.c_str());
    std::printf("\n|---|");
    for (size_t i = 0; i < all.front().second.stages.size(); ++i) std::printf("---|");
    std::printf("\n");
    for (const auto& a : all) {
        std::printf("| %s |", a.first.c_str());
        for (const auto& kv : a.second.stages) std::printf(" %.1f |", kv.second);
        std::printf("\n");
    }
    if (defaults.empty()) return 0;
    std::printf(
        "\nOne thread, a new detector per call, median over %d runs, milliseconds.\n\n| image | "
        "detect, point given | estimatePrincipalPoint | estimate / given | --model auto, point "
        "estimated |\n|---|---|---|---|---|\n",
        defaultRuns);
    for (size_t i = 0; i < all.size(); ++i)
        std::printf("| %s | %.0f | %.0f | %.1fx | %.0f |\n", all[i].first.c_str(),
                    defaults[i].given, defaults[i].estimate,
                    defaults[i].estimate / defaults[i].given, defaults[i].automatic);
    return 0;
}
