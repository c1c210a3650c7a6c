// SPDX-License-Identifier: Apache-2.0
// Batch mode of omnicalib detect: several images or folders, in parallel, one detection file per
// image in an output folder and a summary CSV (image,r_vl,lines,status); a deterministic share
// of the list with --shard I/N for job arrays.
#ifndef OMNICALIB_DETECT_BATCH_HPP
#define OMNICALIB_DETECT_BATCH_HPP

#include <opencv2/omnilines/line_image_detector.hpp>
#include <string>
#include <vector>

#include "detection_yaml.hpp"

namespace omnicalib {

//! Everything a batch run needs, as given on the command line of `omnicalib detect`.
struct DetectBatchOptions {
    std::vector<std::string> inputs;  //!< images and folders
    std::string outputDir;            //!< -o: the folder of the results
    std::string model;
    std::string principalPoint;  //!< "" = estimated in each image
    std::string mask;
    bool invertMask = false;
    double hyperFocal = 0;
    bool hyperFocalGiven = false;
    std::string solver = "3pt";
    int seed = 1;
    bool inlierPoints = false;
    cv::omnilines::LineImageDetector::Params params;  //!< from --params (or defaults)
    int threads = 0;
    int jobs = 1;
    std::string shard;    //!< "I/N" or ""
    std::string overlay;  //!< must be empty in batch mode
};

//! A batch run: more than one input, a folder, or --jobs / --shard given.
bool isDetectBatch(const std::vector<std::string>& inputs, bool jobsGiven, bool shardGiven);

/** The images of @p inputs: files as given, folders replaced by their regular files that do not
    start with '.', sorted by path. CliError(EXIT_BAD_INPUT) for a missing path or an empty
    folder. */
std::vector<std::string> expandInputs(const std::vector<std::string>& inputs);

/** Parses "I/N" (0 <= I < N) into @p index and @p count; CliError(EXIT_BAD_INPUT) otherwise. */
void parseShard(const std::string& text, int& index, int& count);

//! The entries k of the sorted @p list with k mod count == index.
std::vector<std::string> shardOf(const std::vector<std::string>& list, int index, int count);

//! The result file name of @p image: its file name without the extension, then ".yaml".
std::string resultName(const std::string& image);

//! CliError(EXIT_BAD_INPUT) when two of @p images have the same resultName().
void requireDistinctResultNames(const std::vector<std::string>& images);

//! Runs the batch; throws CliError for bad input (before any file is written).
void runDetectBatch(const DetectBatchOptions& options);

}  // namespace omnicalib

#endif
