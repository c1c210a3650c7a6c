// SPDX-License-Identifier: Apache-2.0
// The outputs of one omnicalib run, published together when the run succeeds: every file is
// written to a temporary next to its destination and renamed over it only by commit(). A run
// that fails (an exception, an exit code other than 0) leaves every existing file as it was.
#ifndef OMNICALIB_OUTPUT_FILES_HPP
#define OMNICALIB_OUTPUT_FILES_HPP

#include <functional>
#include <mutex>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace omnicalib {

class OutputFiles {
  public:
    OutputFiles() = default;
    //! Removes the temporaries (and the folders created) of a run that did not commit().
    ~OutputFiles();
    OutputFiles(const OutputFiles&) = delete;
    OutputFiles& operator=(const OutputFiles&) = delete;

    /** @brief Writes the output @p path: @p writer fills a temporary next to it, which replaces
        @p path at commit(). Throws CliError(EXIT_BAD_INPUT) when @p path cannot be written (its
        folder is missing or read-only, it is a folder, another output of the run has that
        name), and whatever the writer throws (the temporary is then removed). An empty
        temporary after the writer is an error (EXIT_FAILED). Safe to call from several
        threads. */
    void write(const std::string& path, const std::function<void(const std::string&)>& writer);
    //! A cv::FileStorage document (storageDocument(): YAML, or JSON / XML by the extension).
    void writeStorage(const std::string& path, const std::function<void(cv::FileStorage&)>& body);
    //! A text file, byte for byte.
    void writeText(const std::string& path, const std::string& text);
    //! An image, with cv::imwrite (the encoder from the extension of @p path).
    void writeImage(const std::string& path, const cv::Mat& image);
    /** @brief The temporary of @p path for a file written over time (a CSV row by row, a
        video); the caller fills it, commit() publishes it. Checked as write(). */
    std::string reserve(const std::string& path);
    //! Drops an output written or reserved earlier: its temporary is removed now.
    void discard(const std::string& path);
    //! Removes @p path at commit(): a stale output this run replaces by nothing.
    void removeAtCommit(const std::string& path);
    /** @brief Creates folder @p path now (its parent must exist) if it does not exist; a run
        that does not commit removes it again when it is still empty. */
    void createFolder(const std::string& path);
    /** @brief Renames every temporary over its destination, in the order written, and removes
        what removeAtCommit() named. CliError(EXIT_FAILED) if a rename fails (the remaining
        temporaries are removed). */
    void commit();

  private:
    struct Entry {
        std::string path;
        std::string tmp;
    };
    std::string add(const std::string& path);
    void rollback();

    std::mutex mutex_;
    std::vector<Entry> entries_;
    std::vector<std::string> removals_;
    std::vector<std::string> createdFolders_;
    bool committed_ = false;
};

}  // namespace omnicalib

#endif
