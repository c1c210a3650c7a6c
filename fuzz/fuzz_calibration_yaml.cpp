// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the strict calibration readers of omnicalib (--calibration of rectify /
// export, CALIB.yaml of fit). Both take a path, so each input is written to one scratch file
// per process. Bad input must end in CliError (exit 2); an accepted file must hold a valid
// camera (finite, positive r_vl or focal and image size; a para H_c that passes validate()).
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "calibration_yaml.hpp"
#include "cli_common.hpp"
#include "para_calibration_file.hpp"

namespace {

void require(bool condition) {
    if (!condition) std::abort();  // a reader accepted an invalid calibration: a finding
}

const std::string& scratchPath() {
    static const std::string path =
        "/tmp/omnilines_fuzz_calibration_" + std::to_string(getpid()) + ".yaml";
    return path;
}

bool writeScratch(const uint8_t* data, size_t size) {
    std::FILE* f = std::fopen(scratchPath().c_str(), "wb");
    if (!f) return false;
    const bool ok = std::fwrite(data, 1, size, f) == size;
    return std::fclose(f) == 0 && ok;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (!writeScratch(data, size)) return 0;
    try {
        const omnicalib::CalibrationFile c = omnicalib::readCalibrationYaml(scratchPath());
        require(c.imageSize.width > 0 && c.imageSize.height > 0);
        // Perspective has no finite r_vl: its parameter is the focal (CameraModel::hyperFocal).
        const bool perspective = c.camera.type() == cv::omnilines::MODEL_PERSPECTIVE;
        const double parameter = perspective ? c.camera.hyperFocal() : c.camera.rvl();
        require(std::isfinite(parameter) && parameter > 0);
        require(std::isfinite(c.camera.principalPoint().x) &&
                std::isfinite(c.camera.principalPoint().y));
    } catch (const omnicalib::CliError& e) {
        require(e.code() == omnicalib::EXIT_BAD_INPUT);
    }
    try {
        const cv::omnilines::ParacatadioptricIntrinsics p =
            omnicalib::readParaCalibration(scratchPath());
        require(std::isfinite(p.fc) && p.fc > 0 && std::isfinite(p.rc) && p.rc > 0);
        require(std::isfinite(p.sk) && std::isfinite(p.cx) && std::isfinite(p.cy));
    } catch (const omnicalib::CliError& e) {
        require(e.code() == omnicalib::EXIT_BAD_INPUT);
    }
    std::remove(scratchPath().c_str());
    return 0;
}
