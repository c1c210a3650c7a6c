// SPDX-License-Identifier: Apache-2.0
// Why the Mei export (export_mei.cpp) refines xi by its own golden-section search: it against
// NLopt's BOBYQA (export_detail::MEI_XI_NLOPT, from the best grid value, to the golden
// section's final bracket) where it is used, fitMeiModel() of the fitted models (equiangular,
// equisolid, orthographic) on the 1280 x 960 image of doc/beyond.md (principal point (641.3,
// 478.6), the field of view of its farthest corner, tolerance 0.1 px) for r_vl from 300 to
// 1000 px. Measured: how often xi, the covered field (deg, %.1f as in the doc's table) and the
// largest error (px, %.3g) differ, the median and largest relative difference of xi, and the
// time per fitMeiModel() call (each case run by both in turn). A benchmark, never a test.
// Usage: bench_mei_xi_search [--repeats K]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <opencv2/omnilines.hpp>
#include <string>
#include <vector>

#include "export_fit_internal.hpp"

using namespace cv;
using namespace cv::omnilines;

namespace {

std::string printed(const char* format, double v) {
    char b[64];
    std::snprintf(b, sizeof b, format, v);
    return b;
}

}  // namespace

int main(int argc, char** argv) {
    int repeats = 3;
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(1, std::atoi(argv[i + 1]));
    const Size size(1280, 960);
    const Point2d pp(641.3, 478.6);
    int cases = 0, xiDiffers = 0, fovDiffers = 0, errorDiffers = 0;
    std::vector<double> rel;
    double seconds2[2] = {0, 0};
    for (int model : {MODEL_EQUIANGULAR, MODEL_EQUISOLID, MODEL_ORTHOGRAPHIC})
        for (double rvl = 300; rvl <= 1000; rvl += 50) {
            const CameraModel camera(model, rvl, pp);
            const double fov = imageMaxElevation(camera, size);
            MeiModel m[2];
            for (int b = 0; b < 2; ++b) {
                export_detail::setMeiXiSearch(static_cast<export_detail::MeiXiSearch>(b));
                const int64 t0 = getTickCount();
                for (int k = 0; k < repeats; ++k) m[b] = fitMeiModel(camera, fov, 0.1);
                seconds2[b] += double(getTickCount() - t0) / getTickFrequency() / repeats;
            }
            ++cases;
            rel.push_back(std::abs(m[1].xi / m[0].xi - 1));
            xiDiffers += printed("%.17g", m[0].xi) != printed("%.17g", m[1].xi);
            fovDiffers += printed("%.1f", 2 * m[0].maxElevation * 180 / CV_PI) !=
                          printed("%.1f", 2 * m[1].maxElevation * 180 / CV_PI);
            errorDiffers += printed("%.3g", m[0].maxError) != printed("%.3g", m[1].maxError);
        }
    export_detail::setMeiXiSearch(export_detail::MEI_XI_GOLDEN);
    std::sort(rel.begin(), rel.end());
    std::printf(
        "| cases | xi differs (%%.17g) | median / max relative xi difference | covered field "
        "differs (%%.1f deg) | largest error differs (%%.3g px) | ms per fit (golden / NLopt) "
        "|\n|---|---|---|---|---|---|\n| %d | %d | %.2g / %.2g | %d | %d | %.1f / %.1f |\n",
        cases, xiDiffers, rel[rel.size() / 2], rel.back(), fovDiffers, errorDiffers,
        1e3 * seconds2[0] / cases, 1e3 * seconds2[1] / cases);
    return 0;
}
