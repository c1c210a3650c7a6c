// SPDX-License-Identifier: Apache-2.0
// omnicalib detect in batch mode: see detect_batch.hpp and doc/file-formats.md.
#include "detect_batch.hpp"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <opencv2/core/utility.hpp>
#include <thread>

#include "cli_common.hpp"
#include "detect_choices.hpp"
#include "output_files.hpp"
#include "progress.hpp"

namespace omnicalib {

using namespace cv::omnilines;

namespace {

bool isDirectory(const std::string& path) {
    struct stat st;
    return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string realPath(const std::string& path) {
    char buf[PATH_MAX];
    return ::realpath(path.c_str(), buf) ? std::string(buf) : path;
}

std::string baseName(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string lowerExtension(const std::string& path) {
    const std::string name = baseName(path);
    const size_t dot = name.find_last_of('.');
    std::string ext = dot == std::string::npos ? "" : name.substr(dot + 1);
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

//! A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

struct Row {
    std::string image;
    double rvl = 0;
    int lines = 0;
    std::string status = "failed";
};

struct Job {
    const DetectBatchOptions* o = nullptr;
    std::string outputDir;  //!< -o without a trailing slash
    OutputFiles* outputs = nullptr;
    int model = 0;
    bool ppGiven = false;
    cv::Point2d pp;
    cv::Mat mask;
    LineImageDetector::Params params;
};

//! Detects one image and writes its result file; every failure becomes the row's status.
void processImage(const Job& job, Row& row) {
    cv::Mat image;
    try {
        image = readGrayImage(row.image);
    } catch (const CliError&) {
        row.status = "unreadable";
        return;
    }
    const cv::Point2d pp = job.pp;
    if (job.ppGiven) {
        if (pp.x < 0 || pp.y < 0 || pp.x > image.cols - 1 || pp.y > image.rows - 1) {
            row.status = "principal_point_outside";
            return;
        }
    }
    if (!job.mask.empty() && job.mask.size() != image.size()) {
        row.status = "mask_size";
        return;
    }
    // As the single-image command: the principal point estimated unless given, --model auto.
    DetectionResult result;
    DetectionChoices choices;
    try {
        detectWithChoices(job.params, image, job.mask, job.model, job.ppGiven ? &pp : nullptr,
                          result, choices);
    } catch (const cv::Exception&) {
        row.status = "failed";
        return;
    }
    if (!result.found()) {
        row.status = "no_lines";
        return;
    }
    if (!unreliableReason(result).empty()) {
        row.status = "unreliable";
        return;
    }
    DetectionProvenance prov;
    prov.image = row.image;
    prov.solver = job.o->solver;
    prov.seed = job.o->seed;
    prov.inlierPoints = job.o->inlierPoints;
    try {
        job.outputs->writeStorage(job.outputDir + "/" + resultName(row.image),
                                  [&](cv::FileStorage& fs) {
                                      writeDetection(fs, result, prov);
                                      writeDetectionChoices(fs, choices);
                                  });
    } catch (const std::exception&) {
        row.status = "write_failed";
        return;
    }
    row.rvl = result.rvl;
    row.lines = static_cast<int>(result.lines.size());
    row.status = "ok";
}

//! Checks the output folder @p dir (-o without its trailing slash) before any work.
void prepareOutputDir(const std::string& dir, const std::vector<std::string>& folders) {
    if (dir.empty()) badInput("-o DIR is required");
    const std::string ext = lowerExtension(dir);
    if (ext == "yaml" || ext == "yml" || ext == "json" || ext == "xml" || ext == "csv")
        badInput("-o '" + dir +
                 "' must be a folder in batch mode (several images or a directory as input)");
    struct stat st;
    if (stat(dir.c_str(), &st) == 0) {
        if (!S_ISDIR(st.st_mode)) badInput("-o '" + dir + "' exists and is not a folder");
        if (access(dir.c_str(), W_OK) != 0)
            badInput("-o '" + dir + "': the folder is not writable");
        for (const std::string& f : folders)
            if (realPath(f) == realPath(dir))
                badInput("-o '" + dir + "' is an input folder; choose another folder");
        return;
    }
    // A new folder: its parent must exist and be writable (checked like any output path).
    requireWritable(dir);
}

}  // namespace

std::string resultName(const std::string& image) {
    const std::string name = baseName(image);
    const size_t dot = name.find_last_of('.');
    return (dot == std::string::npos || dot == 0 ? name : name.substr(0, dot)) + ".yaml";
}

void requireDistinctResultNames(const std::vector<std::string>& images) {
    std::map<std::string, std::string> names;
    for (const std::string& img : images) {
        const auto it = names.emplace(resultName(img), img);
        if (!it.second)
            badInput("'" + img + "' and '" + it.first->second + "' would both write '" +
                     resultName(img) + "'");
    }
}

bool isDetectBatch(const std::vector<std::string>& inputs, bool jobsGiven, bool shardGiven) {
    if (inputs.size() != 1 || jobsGiven || shardGiven) return true;
    return isDirectory(inputs.front());
}

std::vector<std::string> expandInputs(const std::vector<std::string>& inputs) {
    std::vector<std::string> out;
    for (const std::string& in : inputs) {
        struct stat st;
        if (stat(in.c_str(), &st) != 0) badInput("cannot open '" + in + "': no such file");
        if (!S_ISDIR(st.st_mode)) {
            out.push_back(in);
            continue;
        }
        DIR* dir = opendir(in.c_str());
        if (!dir) badInput("cannot read folder '" + in + "'");
        size_t added = 0;
        const std::string prefix = in.back() == '/' ? in : in + "/";
        while (const dirent* e = readdir(dir)) {
            const std::string name = e->d_name;
            if (name.empty() || name[0] == '.') continue;
            struct stat fst;
            if (stat((prefix + name).c_str(), &fst) != 0 || !S_ISREG(fst.st_mode)) continue;
            out.push_back(prefix + name);
            ++added;
        }
        closedir(dir);
        if (added == 0) badInput("folder '" + in + "' holds no file");
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

void parseShard(const std::string& text, int& index, int& count) {
    const size_t slash = text.find('/');
    auto number = [&](const std::string& s, int& v) {
        if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
            return false;
        v = std::atoi(s.c_str());
        return true;
    };
    if (slash == std::string::npos || !number(text.substr(0, slash), index) ||
        !number(text.substr(slash + 1), count) || count < 1 || index >= count)
        badInput("--shard '" + text + "' must be I/N with integers 0 <= I < N (e.g. 0/4)");
}

std::vector<std::string> shardOf(const std::vector<std::string>& list, int index, int count) {
    std::vector<std::string> out;
    for (size_t k = static_cast<size_t>(index); k < list.size(); k += static_cast<size_t>(count))
        out.push_back(list[k]);
    return out;
}

void runDetectBatch(const DetectBatchOptions& o) {
    // Every check comes before the first file is written.
    if (!o.overlay.empty())
        badInput("--overlay draws one image; it cannot be used with several images");
    if (o.jobs < 1) badInput("--jobs must be >= 1");
    if (o.threads < 0) badInput("--threads must be >= 0");
    int shardIndex = 0, shardCount = 1;
    if (!o.shard.empty()) parseShard(o.shard, shardIndex, shardCount);
    Job job;
    job.o = &o;
    job.outputDir = folderPath(o.outputDir);
    job.model = parseModel(o.model, MODELS_WITH_RVL_OR_AUTO);
    // The bound of omnicalib models: a focal beyond 1e7 px is a parabolic mirror (use para).
    if (o.hyperFocalGiven &&
        !(std::isfinite(o.hyperFocal) && o.hyperFocal > 0 && o.hyperFocal <= 1e7))
        badInput("--hyper-focal must be a number in (0, 1e7] pixels");
    requireHyperFocal(job.model, o.hyperFocalGiven);
    job.params = o.params;
    job.params.solver = parseSolver(o.solver);
    job.params.seed = o.seed;
    if (modelNeedsHyperFocal(job.model) || (job.model == kAutoModel && o.hyperFocalGiven))
        job.params.hyperFocal = o.hyperFocal;
    job.ppGiven = !o.principalPoint.empty();
    if (job.ppGiven) job.pp = parsePoint(o.principalPoint, "--principal-point");
    if (!o.mask.empty()) job.mask = readMaskFile(o.mask, cv::Size(), o.invertMask);
    job.params.maskPolarity = maskPolarityOption(o.invertMask);
    const std::vector<std::string> all = expandInputs(o.inputs);
    requireDistinctResultNames(all);
    std::vector<std::string> folders;
    for (const std::string& in : o.inputs)
        if (isDirectory(in)) folders.push_back(in);
    prepareOutputDir(job.outputDir, folders);
    const std::string summary = job.outputDir + "/" +
                                (shardCount > 1 ? "summary-" + std::to_string(shardIndex) + "-of-" +
                                                      std::to_string(shardCount) + ".csv"
                                                : std::string("summary.csv"));
    // Every result goes to a temporary and is published at the end, only if the run succeeds.
    OutputFiles outputs;
    job.outputs = &outputs;
    outputs.createFolder(job.outputDir);

    const std::vector<std::string> mine = shardOf(all, shardIndex, shardCount);
    std::vector<Row> rows(mine.size());
    for (size_t i = 0; i < mine.size(); ++i) rows[i].image = mine[i];
    if (o.threads > 0) setWorkerThreads(o.threads);
    Progress progress("detect", static_cast<long>(rows.size()));
    std::atomic<size_t> next(0), done(0);
    std::mutex progressMutex;
    auto worker = [&]() {
        for (size_t i = next++; i < rows.size(); i = next++) {
            processImage(job, rows[i]);
            const size_t d = ++done;
            std::lock_guard<std::mutex> lock(progressMutex);
            progress.update(static_cast<long>(d));
        }
    };
    const int workers = std::max(1, std::min<int>(o.jobs, static_cast<int>(rows.size())));
    std::vector<std::thread> pool;
    for (int w = 1; w < workers; ++w) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    progress.finish();

    std::map<std::string, int> counts;
    std::string tally;
    for (const Row& r : rows) ++counts[r.status];
    for (const auto& c : counts) tally += ", " + c.first + " " + std::to_string(c.second);
    if (!rows.empty() && counts["ok"] == 0)
        couldNotDo("no line-image found in any of the " + std::to_string(rows.size()) +
                   " images (" + tally.substr(2) + "); nothing was written");
    std::string csv = "image,r_vl,lines,status\n";
    for (const Row& r : rows) {
        csv += csvField(r.image) + ',';
        if (r.status == "ok") csv += cv::format("%.4f", r.rvl);
        csv += ',' + std::to_string(r.lines) + ',' + r.status + '\n';
        // This run's result for the image is no file: an older one would contradict the summary.
        if (r.status != "ok") outputs.removeAtCommit(job.outputDir + "/" + resultName(r.image));
    }
    outputs.writeText(summary, csv);
    outputs.commit();
    std::printf("%s: %zu images%s\n", summary.c_str(), rows.size(), tally.c_str());
}

}  // namespace omnicalib
