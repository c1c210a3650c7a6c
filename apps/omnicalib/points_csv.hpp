// SPDX-License-Identifier: Apache-2.0
// The strict reader of the point files omnicalib calibrate / fit take (POINTS.csv).
#ifndef OMNICALIB_POINTS_CSV_HPP
#define OMNICALIB_POINTS_CSV_HPP

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace omnicalib {

//! The content of a POINTS.csv: the points grouped by line id, ids in increasing order.
struct PointsCsv {
    std::vector<long long> ids;                      //!< the distinct line ids, sorted
    std::vector<std::vector<cv::Point2d> > lines;    //!< points of each id, in file order
    bool hasGradients = false;                       //!< the gu, gv columns were present
    std::vector<std::vector<cv::Vec2d> > gradients;  //!< per point when hasGradients
    size_t rows = 0;                                 //!< data rows read
};

/** @brief Parses the text of a POINTS.csv.

Format: a header line `line,u,v` or `line,u,v,gu,gv`, then one row per point with the same
number of comma-separated fields: an integer line id, and finite numbers (|value| <= 1e9; NaN,
inf and overflowing values such as 1e308 are rejected). Spaces around fields and a final CR
(Windows line ends) are allowed; empty lines are skipped.
@param text the file content. @param name the file name, used in messages.
@throws CliError (EXIT_BAD_INPUT) with "NAME:LINE: what is wrong" for the first bad line, or
"NAME: no points" for a file without data rows. */
PointsCsv parsePointsCsv(const std::string& text, const std::string& name);

//! Reads and parses a file (CliError naming the file when it cannot be read).
PointsCsv readPointsCsv(const std::string& path);

}  // namespace omnicalib

#endif
