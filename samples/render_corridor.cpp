// SPDX-License-Identifier: Apache-2.0
// Sample: renders the synthetic corridor once per camera model and view, writes
// <view>_<model>.png and <view>_<model>.yaml (ground truth) into the current folder, and a
// montage of all of them with the model names (simulated_models.png), and one image with its
// ground-truth curves drawn on it (simulated_truth.png: long curved lines red, others green).
#include <algorithm>
#include <cstdio>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/simulation.hpp>

int main() {
    using namespace cv::omnilines;
    const cv::Size size(640, 480);
    const cv::Point2d pp(size.width / 2.0, size.height / 2.0);
    const double rvl = rvlForImage(size, 0.7);  // 0.7 of the half-diagonal
    const Scene scene = Scene::corridor();
    const std::vector<std::string> models = cameraModelNames();
    const cv::Size tile(size.width / 2, size.height / 2);
    cv::Mat montage(2 * tile.height, static_cast<int>(models.size()) * tile.width, CV_8UC1,
                    cv::Scalar(0));
    for (int view : {VIEW_CORRIDOR, VIEW_VERTICAL}) {
        const char* viewName = view == VIEW_CORRIDOR ? "corridor" : "vertical";
        const CameraPose pose = presetPose(scene, view);
        for (size_t m = 0; m < models.size(); ++m) {
            const int type = cameraModelFromName(models[m]);
            const CameraModel camera = type == MODEL_PERSPECTIVE
                                           ? CameraModel::perspective(0.5 * rvl, pp)
                                           : CameraModel(type, rvl, pp, rvl);
            RenderParams params;
            params.noiseSigma = 2.0;
            // A 200 degree field of view, as a real fisheye or mirror rim would give.
            if (camera.maxElevation() > 100 * CV_PI / 180) params.maxElevationDegrees = 100;
            const double t0 = static_cast<double>(cv::getTickCount());
            const SyntheticImage img = renderSyntheticImage(camera, size, scene, pose, params);
            const double ms = 1e3 * (cv::getTickCount() - t0) / cv::getTickFrequency();
            const std::string stem = std::string(viewName) + "_" + models[m];
            if (!cv::imwrite(stem + ".png", img.image)) {
                std::fprintf(stderr, "cannot write %s.png\n", stem.c_str());
                return 1;
            }
            saveSyntheticTruth(stem + ".yaml", img);
            std::printf("%-8s %-13s %4zu visible lines, %3zu long and curved  %4.0f ms\n", viewName,
                        models[m].c_str(), img.lines.size(), img.longCurvedLines().size(), ms);

            cv::Mat small;
            cv::resize(img.image, small, tile, 0, 0, cv::INTER_AREA);
            const std::string label = models[m] + (view == VIEW_CORRIDOR ? "" : " (vertical)");
            cv::putText(small, label, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55,
                        cv::Scalar(0), 3, cv::LINE_AA);
            cv::putText(small, label, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55,
                        cv::Scalar(255), 1, cv::LINE_AA);
            if (view == VIEW_VERTICAL && type == MODEL_EQUIANGULAR) {
                cv::Mat overlay;
                cv::cvtColor(img.image, overlay, cv::COLOR_GRAY2BGR);
                const std::vector<int> curved = img.longCurvedLines();
                for (size_t i = 0; i < img.lines.size(); ++i) {
                    const bool isCurved = std::find(curved.begin(), curved.end(),
                                                    static_cast<int>(i)) != curved.end();
                    for (const std::vector<cv::Point2d>& poly : img.lines[i].imagePolylines) {
                        std::vector<cv::Point> pts;
                        for (const cv::Point2d& q : poly)  // 4 bits of sub-pixel precision
                            pts.emplace_back(cvRound(q.x * 16), cvRound(q.y * 16));
                        cv::polylines(overlay, pts, false,
                                      isCurved ? cv::Scalar(0, 0, 255) : cv::Scalar(0, 200, 0), 1,
                                      cv::LINE_AA, 4);
                    }
                }
                if (!cv::imwrite("simulated_truth.png", overlay)) {
                    std::fprintf(stderr, "cannot write simulated_truth.png\n");
                    return 1;
                }
            }
            small.copyTo(montage(cv::Rect(static_cast<int>(m) * tile.width,
                                          view == VIEW_CORRIDOR ? 0 : tile.height, tile.width,
                                          tile.height)));
        }
    }
    if (!cv::imwrite("simulated_models.png", montage)) {
        std::fprintf(stderr, "cannot write simulated_models.png\n");
        return 1;
    }
    return 0;
}
