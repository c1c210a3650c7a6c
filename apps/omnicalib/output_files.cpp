// SPDX-License-Identifier: Apache-2.0
// Outputs published together at the end of a successful run (see output_files.hpp).
#include "output_files.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "cli_common.hpp"
#include "storage_document.hpp"

namespace omnicalib {

OutputFiles::~OutputFiles() {
    if (!committed_) rollback();
}

std::string OutputFiles::add(const std::string& path) {
    requireWritable(path);
    const std::string tmp = temporaryPathFor(path);
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Entry& e : entries_)
        if (e.path == path)
            badInput("two outputs of this command are the same file '" + path + "'");
    entries_.push_back({path, tmp});
    return tmp;
}

void OutputFiles::write(const std::string& path,
                        const std::function<void(const std::string&)>& writer) {
    const std::string tmp = add(path);
    try {
        writer(tmp);
        struct stat st;
        if (stat(tmp.c_str(), &st) != 0 || st.st_size == 0)
            couldNotDo("could not write '" + path + "'");
    } catch (...) {
        discard(path);
        throw;
    }
}

void OutputFiles::writeStorage(const std::string& path,
                               const std::function<void(cv::FileStorage&)>& body) {
    writeText(path, storageDocument(storageFormatFor(path), body));
}

void OutputFiles::writeText(const std::string& path, const std::string& text) {
    write(path, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.close();
        if (!out) couldNotDo("could not write '" + path + "'");
    });
}

void OutputFiles::writeImage(const std::string& path, const cv::Mat& image) {
    write(path, [&](const std::string& tmp) {
        bool ok = false;
        try {
            ok = cv::imwrite(tmp, image);
        } catch (const cv::Exception&) {
            ok = false;
        }
        if (!ok)
            badInput("cannot write image '" + path + "' (unknown image extension or write error)");
    });
}

std::string OutputFiles::reserve(const std::string& path) {
    return add(path);
}

void OutputFiles::discard(const std::string& path) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
        if (it->path == path) {
            std::remove(it->tmp.c_str());
            entries_.erase(it);
            return;
        }
}

void OutputFiles::removeAtCommit(const std::string& path) {
    std::lock_guard<std::mutex> lock(mutex_);
    removals_.push_back(path);
}

void OutputFiles::createFolder(const std::string& path) {
    struct stat st;
    if (stat(path.c_str(), &st) == 0) {
        if (!S_ISDIR(st.st_mode)) badInput("'" + path + "' exists and is not a folder");
        return;
    }
    requireWritable(path);  // its parent exists and is writable
    if (::mkdir(path.c_str(), 0777) != 0)
        couldNotDo("could not create folder '" + path + "': " + std::strerror(errno));
    std::lock_guard<std::mutex> lock(mutex_);
    createdFolders_.push_back(path);
}

void OutputFiles::commit() {
    std::lock_guard<std::mutex> lock(mutex_);
    for (size_t k = 0; k < entries_.size(); ++k) {
        if (std::rename(entries_[k].tmp.c_str(), entries_[k].path.c_str()) == 0) continue;
        const std::string why = std::strerror(errno);
        for (size_t j = k; j < entries_.size(); ++j) std::remove(entries_[j].tmp.c_str());
        const std::string path = entries_[k].path;
        entries_.clear();
        committed_ = true;
        couldNotDo("could not write '" + path + "': " + why);
    }
    for (const std::string& p : removals_) std::remove(p.c_str());
    entries_.clear();
    committed_ = true;
}

void OutputFiles::rollback() {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Entry& e : entries_) std::remove(e.tmp.c_str());
    entries_.clear();
    // Folders this run created, innermost first; rmdir leaves a folder that is not empty.
    for (auto it = createdFolders_.rbegin(); it != createdFolders_.rend(); ++it)
        ::rmdir(it->c_str());
}

}  // namespace omnicalib
