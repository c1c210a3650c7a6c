// SPDX-License-Identifier: Apache-2.0
// LineImageDetector on the real sample images of ../shared/data/real (see its README): r_vl per
// image and its agreement across the images of one camera, with overlays [BC §6.2, Fig. 20].
// The principal point is coarsely estimated, as in [BC §6.2]: the centre of a circle fitted to
// the border of the image's mask (the mirror or lens rim), or the image centre without a mask;
// every image is also run with the image centre, to show how much that choice matters.
//
// Usage: exp_detect_real [--real DIR] [--data DIR] [--figures DIR] [--hyper-focal F]
// Writes DATA/detect_real.csv, FIGURES/real_<image>.jpg (512 px wide) and prints markdown tables.
// Rerun with tools/detect_real.sh. The input images are never copied.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "exp_detect_common.hpp"

using namespace detect_exp;

namespace {

struct Run {
    DetectionResult result;
    double ms = 0;
};

Run detect(const cv::Mat& img, const cv::Mat& mask, int model, cv::Point2d pp, double hf) {
    LineImageDetector::Params p;
    p.hyperFocal = hf;
    Run r;
    const double t0 = nowMs();
    LineImageDetector::create(p)->detect(img, model, pp, r.result, mask);
    r.ms = nowMs() - t0;
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    const Args args(argc, argv);
    const std::string dir = args.get("real", "../shared/data/real");
    const std::string dataDir = args.get("data", "doc/data");
    const std::string figDir = args.get("figures", "doc/figures");
    // The hypercatadioptric camera comes without its focal f [BC Table 2]; [BC §4.1] completes
    // the extraction with a rough f. 1000 px gives xi = cos(atan(r_vl / f)) ~ 0.9 for
    // r_vl ~ 480 px, a common hyperbolic mirror; the sweep at the end shows what f changes.
    const double hyperFocal = std::atof(args.get("hyper-focal", "1000").c_str());
    if (!exists(dir + "/README.md")) {
        std::fprintf(stderr, "no real images in '%s' (use --real DIR)\n", dir.c_str());
        return 1;
    }
    FILE* csv = std::fopen((dataDir + "/detect_real.csv").c_str(), "w");
    if (!csv) {
        std::fprintf(stderr, "cannot write %s/detect_real.csv\n", dataDir.c_str());
        return 1;
    }
    std::fprintf(csv,
                 "image,camera,model,width,height,mask,pp_u,pp_v,pp_source,hyper_focal,rvl,"
                 "rvl_median,native_parameter,lines,ms,rvl_image_centre,lines_image_centre\n");
    std::printf(
        "| image | model | principal point | r_vl | own parameter | line-images | r_vl "
        "with the image centre |\n|---|---|---|---|---|---|---|\n");
    std::map<std::string, std::vector<double> > groups, groupsCentre;
    for (const RealImage& ri : kRealImages) {
        const std::string path = dir + "/" + ri.name + ".jpg";
        const cv::Mat img = cv::imread(path, cv::IMREAD_GRAYSCALE);
        if (img.empty()) {
            std::fprintf(stderr, "cannot read %s\n", path.c_str());
            continue;
        }
        cv::Mat mask;
        const std::string maskPath = dir + "/" + ri.name + ".pbm";
        if (exists(maskPath)) {
            mask = readRealMask(maskPath);
        }
        const cv::Point2d centre((img.cols - 1) / 2.0, (img.rows - 1) / 2.0);
        cv::Point2d pp = centre;
        std::string source = "image centre";
        double radius = 0;
        if (!mask.empty() && maskCircleCentre(mask, pp, radius)) source = "mask circle";
        const double hf = ri.model == MODEL_HYPER ? hyperFocal : 0;
        const Run run = detect(img, mask, ri.model, pp, hf);
        const Run atCentre = detect(img, mask, ri.model, centre, hf);
        const DetectionResult& r = run.result;
        std::fprintf(csv, "%s,%s,%s,%d,%d,%d,%.2f,%.2f,%s,%.1f,%.3f,%.3f,%.3f,%zu,%.1f,%.3f,%zu\n",
                     ri.name, ri.group, cameraModelName(ri.model).c_str(), img.cols, img.rows,
                     mask.empty() ? 0 : 1, pp.x, pp.y, source.c_str(), hf, r.rvl, r.rvlMedian,
                     r.nativeParameter, r.lines.size(), run.ms, atCentre.result.rvl,
                     atCentre.result.lines.size());
        std::printf("| %s | %s | (%.1f, %.1f) %s | %.1f | %.1f | %zu | %.1f |\n", ri.name,
                    cameraModelName(ri.model).c_str(), pp.x, pp.y, source.c_str(), r.rvl,
                    r.nativeParameter, r.lines.size(), atCentre.result.rvl);
        if (r.found()) groups[ri.group].push_back(r.rvl);
        if (atCentre.result.found()) groupsCentre[ri.group].push_back(atCentre.result.rvl);
        // The overlay, 512 px wide.
        cv::Mat overlay = img.clone();
        drawDetection(overlay, r, std::max(2, img.cols / 400));
        cv::Mat small;
        cv::resize(overlay, small, cv::Size(512, img.rows * 512 / img.cols), 0, 0, cv::INTER_AREA);
        cv::imwrite(figDir + "/real_" + ri.name + ".jpg", small, {cv::IMWRITE_JPEG_QUALITY, 85});
    }
    std::fclose(csv);
    std::printf(
        "\n| camera | images | r_vl mean | std | (max - min) / mean | with the image "
        "centre: mean, (max - min) / mean |\n|---|---|---|---|---|---|\n");
    for (const auto& g : groups) {
        const std::vector<double>& v = g.second;
        const double m = mean(v);
        double sq = 0;
        for (double x : v) sq += (x - m) * (x - m);
        const double sd = v.size() > 1 ? std::sqrt(sq / (v.size() - 1)) : 0;
        const auto mm = std::minmax_element(v.begin(), v.end());
        const std::vector<double>& c = groupsCentre[g.first];
        const auto cm = c.empty() ? std::make_pair(v.begin(), v.begin())
                                  : std::minmax_element(c.begin(), c.end());
        std::printf("| %s | %zu | %.1f | %.1f | %.1f %% | %.1f, %.1f %% |\n", g.first.c_str(),
                    v.size(), m, sd, 100 * (*mm.second - *mm.first) / m, mean(c),
                    c.empty() ? 0.0 : 100 * (*cm.second - *cm.first) / mean(c));
    }
    // The hyper focal sweep.
    std::printf(
        "\n| hyper focal f (px) | xi | r_vl per image | mean | (max - min) / mean |\n"
        "|---|---|---|---|---|\n");
    for (double f : {300.0, 500.0, 700.0, 1000.0, 1500.0, 2000.0, 3000.0, 5000.0}) {
        std::vector<double> v;
        std::string list;
        for (const RealImage& ri : kRealImages) {
            if (ri.model != MODEL_HYPER) continue;
            const cv::Mat img = cv::imread(dir + "/" + ri.name + ".jpg", cv::IMREAD_GRAYSCALE);
            const std::string maskPath = dir + "/" + ri.name + ".pbm";
            if (img.empty() || !exists(maskPath)) continue;
            const cv::Mat mask = readRealMask(maskPath);
            cv::Point2d pp((img.cols - 1) / 2.0, (img.rows - 1) / 2.0);
            double radius;
            maskCircleCentre(mask, pp, radius);
            const Run run = detect(img, mask, MODEL_HYPER, pp, f);
            if (!run.result.found()) continue;
            v.push_back(run.result.rvl);
            list += (list.empty() ? "" : ", ") + cv::format("%.1f", run.result.rvl);
        }
        if (v.empty()) continue;
        const auto mm = std::minmax_element(v.begin(), v.end());
        const double m = mean(v);
        std::printf("| %.0f | %.3f | %s | %.1f | %.1f %% |\n", f, f / std::hypot(m, f),
                    list.c_str(), m, 100 * (*mm.second - *mm.first) / m);
    }
    return 0;
}
