// SPDX-License-Identifier: Apache-2.0
// Runs the real omnicalib binary from tests: exit code, signal, stdout and stderr.
#ifndef OMNILINES_TEST_CLI_RUNNER_HPP
#define OMNILINES_TEST_CLI_RUNNER_HPP

#include <string>
#include <vector>

namespace omnilines_test {

struct CliResult {
    int exitCode = -1;  //!< the process's exit code, -1 if it died by a signal
    int signal = 0;     //!< the signal that ended it, 0 if it exited
    std::string out;    //!< everything printed on stdout
    std::string err;    //!< everything printed on stderr
    //! Number of lines on stderr.
    int errLines() const;
};

//! The path of the omnicalib binary under test ("" when the build has no CLI); the environment
//! variable OMNICALIB_UNDER_TEST names another one (an older build, to see a test fail).
std::string omnicalibPath();

/** @brief Runs omnicalib with @p args (no shell: arguments are passed as they are) and waits at
    most @p timeoutSeconds; a process still running then is killed and reported with its signal. */
CliResult runOmnicalib(const std::vector<std::string>& args, int timeoutSeconds = 120);

//! How runProgram() starts a process.
struct RunOptions {
    std::string workingDir;                //!< "" = the test's
    std::vector<std::string> environment;  //!< NAME=VALUE added to the test's environment
    bool stderrTerminal = false;           //!< stderr is a pseudo-terminal (isatty is true)
    int timeoutSeconds = 120;
};

//! Runs the program @p exe (a path) with @p args as runOmnicalib() does, with @p options.
CliResult runProgram(const std::string& exe, const std::vector<std::string>& args,
                     const RunOptions& options);

//! A fresh empty folder under the build tree for one test's files; removed and recreated.
std::string scratchDir(const std::string& name);

//! True if a file (or anything) exists at @p path.
bool pathExists(const std::string& path);

//! Lists the names in folder @p dir (no "." and "..").
std::vector<std::string> listDir(const std::string& dir);

//! Writes @p bytes to @p path (binary).
void writeFile(const std::string& path, const std::string& bytes);

//! The bytes of the file at @p path ("" when it cannot be read).
std::string readFile(const std::string& path);

//! How often @p what occurs in @p text (overlapping occurrences counted).
size_t countOf(const std::string& text, const std::string& what);

}  // namespace omnilines_test

#endif
