// SPDX-License-Identifier: Apache-2.0
// Model selection from the line-images (selectCameraModel): rendered 1024 x 768 corridor images of
// every model (both views, perturbed poses), each given to selectCameraModel with the candidates
// para (for the para/stereographic family), hyper (f = r_vl, the focal of the experiments),
// equiangular, orthographic and equisolid; measured: the confusion between families, the
// right-family rate per model and the margin to the runner-up.
//
// Usage: exp_model_selection [--images N] [--rvl PX] [--estimate-pp] [--data DIR] [--tag NAME]
// --estimate-pp: the principal point is estimated per candidate (true point 0-30 px off the
// centre); otherwise the true point is given. Writes DIR/model_selection_TAG.csv (one row per
// image) and prints the confusion table. Rerun: tools/model_selection.sh.
#include <opencv2/omnilines/model_selection.hpp>

#include "exp_detect_common.hpp"

using namespace detect_exp;

int main(int argc, char** argv) {
    const Args args(argc, argv);
    const int images = args.getInt("images", 10);
    const double rvl = std::atof(args.get("rvl", "500").c_str());
    const bool estimatePP = args.has("estimate-pp");
    const std::string dataDir = args.get("data", "doc/data");
    const std::string tag = args.get("tag", estimatePP ? "estimated_pp" : "given_pp");
    const cv::Size size(1024, 768);
    const cv::Point2d centre(511.5, 383.5);
    const std::string csvPath = dataDir + "/model_selection_" + tag + ".csv";
    FILE* csv = std::fopen(csvPath.c_str(), "w");
    if (!csv) {
        std::fprintf(stderr, "cannot write %s\n", csvPath.c_str());
        return 1;
    }
    const std::vector<int> candidates = {MODEL_PARA, MODEL_HYPER, MODEL_EQUIANGULAR,
                                         MODEL_ORTHOGRAPHIC, MODEL_EQUISOLID};
    std::vector<std::string> families;
    for (int m : candidates) families.push_back(cameraModelFamily(m));
    std::fprintf(csv, "model,image,chosen,score,runner_up,runner_up_score,ratio");
    for (const std::string& f : families) std::fprintf(csv, ",score_%s", f.c_str());
    std::fprintf(csv, ",ms\n");
    std::printf("| true model | images | right family |");
    for (const std::string& f : families) std::printf(" %s |", f.c_str());
    std::printf(" median runner-up / chosen score |\n|---|---|---|");
    for (size_t i = 0; i < families.size(); ++i) std::printf("---|");
    std::printf("---|\n");
    const Scene scene = Scene::corridor();
    const double hf = experimentHyperFocal(rvl);
    for (int model : detectionModels()) {
        std::map<std::string, int> chosen;
        std::vector<double> ratios;
        int right = 0;
        cv::RNG rng(static_cast<uint64>(model) * 613 + 29);
        for (int i = 0; i < images; ++i) {
            cv::Point2d truePP = centre;
            if (estimatePP) {
                const double offset = rng.uniform(0.0, 30.0), a = rng.uniform(0.0, 2 * CV_PI);
                truePP += cv::Point2d(offset * std::cos(a), offset * std::sin(a));
            }
            const CameraModel camera(model, rvl, truePP, model == MODEL_HYPER ? hf : 0);
            const int view = i % 2 ? VIEW_VERTICAL : VIEW_CORRIDOR;
            const uint64 seed = 7919ull * static_cast<uint64>(model) + static_cast<uint64>(i) + 501;
            RenderParams rp;
            rp.maxElevationDegrees = model == MODEL_ORTHOGRAPHIC ? 0 : 105;
            rp.noiseSeed = seed;
            const SyntheticImage truth = renderSyntheticImage(
                camera, size, scene, presetPose(scene, view).perturbed(scene, 2.0, 0.1, seed), rp);
            LineImageDetector::Params dp;
            dp.hyperFocal = hf;
            ModelSelectionParams sp;
            sp.candidates = candidates;
            sp.estimatePrincipalPoint = estimatePP;
            sp.principalPoint = truePP;
            DetectionResult res;
            ModelSelection sel;
            PrincipalPointEstimate est;
            const double t0 = nowMs();
            selectCameraModel(LineImageDetector::create(dp), truth.image, sp, res, sel, est);
            const double ms = nowMs() - t0;
            const std::string got = sel.model >= 0 ? sel.family : "none";
            ++chosen[got];
            if (got == cameraModelFamily(model)) ++right;
            const double ratio = sel.score > 0 ? sel.runnerUpScore / sel.score : std::nan("");
            ratios.push_back(ratio);
            std::fprintf(csv, "%s,%d,%s,%.5f,%s,%.5f,%.4f", cameraModelName(model).c_str(), i,
                         got.c_str(), sel.score, sel.runnerUpFamily.c_str(), sel.runnerUpScore,
                         ratio);
            for (const ModelCandidate& c : sel.candidates) std::fprintf(csv, ",%.5f", c.score);
            std::fprintf(csv, ",%.0f\n", ms);
            std::fflush(csv);
            std::fprintf(stderr, "\r%s: %d/%d   ", cameraModelName(model).c_str(), i + 1, images);
        }
        std::printf("| %s | %d | %.0f %% |", cameraModelName(model).c_str(), images,
                    100.0 * right / images);
        for (const std::string& f : families) std::printf(" %d |", chosen[f]);
        std::printf(" %.3f |\n", median(ratios));
        std::fflush(stdout);
    }
    std::fprintf(stderr, "\n");
    std::fclose(csv);
    return 0;
}
