// SPDX-License-Identifier: Apache-2.0
// Reads an omnicalib output with cv::FileStorage and with a second, independent reader (PyYAML,
// or Python's json, through test/canonical_dump.py and the system python /usr/bin/python3), as
// one canonical text each, so that a test can require that both read the same thing.
#ifndef OMNILINES_TEST_STORAGE_CROSSCHECK_HPP
#define OMNILINES_TEST_STORAGE_CROSSCHECK_HPP

#include <opencv2/core.hpp>
#include <string>

namespace omnilines_test {

//! The canonical text of a FileStorage node: maps, sequences, ints, reals, strings (hex bytes).
std::string canonicalNode(const cv::FileNode& node);
//! The canonical text of what cv::FileStorage reads from @p path ("error: ..." if it cannot).
std::string canonicalFileStorage(const std::string& path);

//! What the second reader reported.
struct PythonReading {
    bool available = false;  //!< /usr/bin/python3 (and, for YAML, python3-yaml) is installed
    bool ok = false;         //!< it read the file
    std::string text;        //!< the canonical text, or the reader's error
};
//! Reads @p path with PyYAML (@p json false) or Python's json (@p json true).
PythonReading canonicalPython(const std::string& path, bool json);

//! Why the second reader is missing ("" when it is there), for OMNILINES_SKIP.
std::string pythonYamlMissing();

}  // namespace omnilines_test

#endif
