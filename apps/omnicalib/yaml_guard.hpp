// SPDX-License-Identifier: Apache-2.0
// A guard against cv::FileStorage parses that never end.
#ifndef OMNICALIB_YAML_GUARD_HPP
#define OMNICALIB_YAML_GUARD_HPP

#include <string>

namespace omnicalib {

/** @brief True when cv::FileStorage(@p source, @p flags) returns (opened, or failed with an
    exception) within @p seconds and without crashing. OpenCV 4.6's YAML parser loops forever on
    some malformed input (for example " -c\nc\n-", found by fuzz_calibration_yaml), so the parse
    is tried first in a child process, which is killed at the deadline; the caller then parses
    again itself. @p source is a path, or the content itself with cv::FileStorage::MEMORY. */
bool fileStorageParsesInTime(const std::string& source, int flags, double seconds = 5);

}  // namespace omnicalib

#endif
