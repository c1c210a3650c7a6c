// SPDX-License-Identifier: Apache-2.0
// Influence of the principal point error on LineImageDetector [BC §6.1, Fig. 19]: r_vl = 750 px,
// 1024 x 768 (the paper's setting), for every model; the detector is given the true principal
// point plus Gaussian noise of standard deviation sigma (per axis); measured: the r_vl error and
// the angle between the normals of the line-images on a truth line and the true normals.
//
// Usage: exp_detect_pp_error [--images N] [--data DIR]
// Writes DIR/detect_pp_error.csv (per model and sigma) and prints a markdown table. Rerun with
// the plots: tools/detect_accuracy.sh.
#include <opencv2/core.hpp>

#include "exp_detect_common.hpp"

using namespace detect_exp;

int main(int argc, char** argv) {
    const Args args(argc, argv);
    const int images = args.getInt("images", 10);
    const std::string dataDir = args.get("data", "doc/data");
    const cv::Size size(1024, 768);
    const cv::Point2d pp(511.5, 383.5);
    const double rvl = 750;
    const double sigmas[] = {0, 1, 2, 3, 4, 6, 8, 10};
    FILE* csv = std::fopen((dataDir + "/detect_pp_error.csv").c_str(), "w");
    if (!csv) {
        std::fprintf(stderr, "cannot write %s/detect_pp_error.csv\n", dataDir.c_str());
        return 1;
    }
    std::fprintf(csv,
                 "model,sigma_px,images,failures,median_abs_rel_error_pct,mean_abs_rel_error_pct,"
                 "median_angle_deg,mean_angle_deg\n");
    std::printf(
        "| model | sigma (px) | median abs r_vl error | median normal error | mean "
        "normal error |\n|---|---|---|---|---|\n");
    const Scene scene = Scene::corridor();
    for (int model : detectionModels()) {
        const double hf = model == MODEL_HYPER ? experimentHyperFocal(rvl) : 0;
        const CameraModel camera(model, rvl, pp, hf);
        // One render per image, shared by every sigma: half along the corridor, half vertical.
        std::vector<SyntheticImage> renders;
        for (int i = 0; i < images; ++i) {
            const int view = i % 2 ? VIEW_VERTICAL : VIEW_CORRIDOR;
            const uint64 seed = 7919ull * static_cast<uint64>(model) + static_cast<uint64>(i) + 1;
            RenderParams rp;
            rp.maxElevationDegrees = model == MODEL_ORTHOGRAPHIC ? 0 : 105;
            rp.noiseSeed = seed;
            renders.push_back(renderSyntheticImage(
                camera, size, scene, presetPose(scene, view).perturbed(scene, 2.0, 0.1, seed), rp));
            std::fprintf(stderr, "\r%s: rendered %d/%d   ", cameraModelName(model).c_str(), i + 1,
                         images);
        }
        for (double sigma : sigmas) {
            std::vector<double> err, angles;
            int failures = 0;
            cv::RNG rng(static_cast<uint64>(model) * 131 + static_cast<uint64>(sigma * 10) + 7);
            for (const SyntheticImage& truth : renders) {
                cv::Point2d used(pp.x + rng.gaussian(sigma), pp.y + rng.gaussian(sigma));
                LineImageDetector::Params p;
                p.hyperFocal = hf;
                DetectionResult res;
                LineImageDetector::create(p)->detect(truth.image, model, used, res);
                const Evaluation e = evaluate(truth, res);
                if (!res.found()) ++failures;
                err.push_back(std::abs(e.rvlRelativeError) * 100);
                angles.insert(angles.end(), e.angles.begin(), e.angles.end());
            }
            std::fprintf(csv, "%s,%.1f,%d,%d,%.4f,%.4f,%.4f,%.4f\n", cameraModelName(model).c_str(),
                         sigma, images, failures, median(err), mean(err), median(angles),
                         mean(angles));
            std::printf("| %s | %.0f | %.3f %% | %.3f deg | %.3f deg |\n",
                        cameraModelName(model).c_str(), sigma, median(err), median(angles),
                        mean(angles));
            std::fflush(stdout);
        }
    }
    std::fprintf(stderr, "\n");
    std::fclose(csv);
    return 0;
}
