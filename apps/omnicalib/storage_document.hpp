// SPDX-License-Identifier: Apache-2.0
// The one writer of omnicalib's YAML / JSON / XML files: cv::FileStorage writes the document in
// memory, and the text is then made readable as intended by other readers too (PyYAML, any YAML
// 1.2 parser, Python's json). What a reader can rely on is listed in doc/file-formats.md.
#ifndef OMNICALIB_STORAGE_DOCUMENT_HPP
#define OMNICALIB_STORAGE_DOCUMENT_HPP

#include <functional>
#include <opencv2/core.hpp>
#include <string>

namespace omnicalib {

//! The cv::FileStorage format of an output name: JSON for .json, XML for .xml, else YAML.
int storageFormatFor(const std::string& path);

/** @brief The text of the document that @p body writes into a cv::FileStorage of @p format
    (cv::FileStorage::FORMAT_YAML, FORMAT_JSON or FORMAT_XML), made portable:

    YAML: the `%YAML:1.0` directive (which YAML parsers reject) becomes `%YAML 1.2`; the entries
    of flow maps get a space after the colon (`{ image: "a.png" }`, not `{ image:"a.png" }`);
    the `!!opencv-matrix` tag is dropped (a matrix is a plain map rows, cols, dt, data, which
    cv::FileStorage still reads as a cv::Mat); a string that a YAML 1.1 reader would take for a
    boolean or null (yes, no, on, off, true, null, ...) is double-quoted; `\'` in a string
    becomes `'` (YAML has no such escape); `.Nan` becomes `.nan`.
    JSON: `\'` becomes `'`; a number that is not finite (`.Nan`, `.Inf`) becomes the string
    "nan", "inf" or "-inf" (JSON has no such numbers).
    XML: unchanged.
    @throws std::logic_error when @p body wrote what cannot be made portable (a key that YAML
    1.1 reads as a boolean or null, a tag other than !!opencv-matrix) or when cv::FileStorage
    cannot read the result: both are programming errors of the caller. */
std::string storageDocument(int format, const std::function<void(cv::FileStorage&)>& body);

/** @brief The portable text of a document cv::FileStorage wrote (see storageDocument()).
    @throws std::logic_error as storageDocument(). */
std::string portableStorageText(const std::string& text, int format);

}  // namespace omnicalib

#endif
