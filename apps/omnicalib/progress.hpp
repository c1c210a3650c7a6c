// SPDX-License-Identifier: Apache-2.0
// Progress of a long omnicalib job on stderr: a bar redrawn in place on a terminal, plain lines
// every few seconds otherwise (a log then shows that the job advances).
#ifndef OMNICALIB_PROGRESS_HPP
#define OMNICALIB_PROGRESS_HPP

#include <cstdio>
#include <functional>
#include <string>

namespace omnicalib {

class Progress {
  public:
    /** @brief Progress of @p total steps (0: unknown) on stderr: the bar when stderr is a
        terminal, else a line every 5 seconds (OMNICALIB_PROGRESS_SECONDS=S sets the interval;
        0 prints a line at every step). */
    Progress(const std::string& label, long total);
    /** @brief The same on @p out; @p terminal chooses the bar, @p intervalSeconds the spacing
        of the plain lines, @p clock returns seconds (for tests). */
    Progress(const std::string& label, long total, std::FILE* out, bool terminal,
             double intervalSeconds, std::function<double()> clock);
    //! @p done steps are complete.
    void update(long done);
    /** @brief The job is over: a terminal gets the final bar (once) and a line break; a log
        that got plain lines gets a last one with the total time. */
    void finish();

  private:
    void printBar(long done, double now);
    void printLine(long done, double now, bool final);

    std::string label_;
    long total_;
    std::FILE* out_;
    bool terminal_;
    double interval_;
    std::function<double()> clock_;
    double start_;
    double lastPrint_;
    long lastDone_ = -1;     //!< the steps of the last bar drawn
    long lastPrinted_ = -1;  //!< the steps of the last plain line
    long done_ = 0;
    bool finished_ = false;
};

}  // namespace omnicalib

#endif
