// SPDX-License-Identifier: Apache-2.0
// omnicalib: line-images and self-calibration of omnidirectional cameras from the command line.
#include <cstdio>
#include <cstdlib>
#include <opencv2/core/utility.hpp>
#include <opencv2/core/utils/logger.hpp>

#include "cli_common.hpp"
#include "command_registry.hpp"

namespace omnicalib {
std::vector<CommandEntry>& commandRegistry() {
    static std::vector<CommandEntry> registry;
    return registry;
}
}  // namespace omnicalib

int main(int argc, char** argv) {
    using namespace omnicalib;
    // Library diagnostics must not reach the user's terminal as raw text.
    cv::redirectError([](int, const char*, const char*, const char*, int, void*) { return 0; });
    // OpenCV's own log lines (codec and backend warnings) are not for the user; set
    // OPENCV_LOG_LEVEL=INFO in the environment to see them.
    if (!std::getenv("OPENCV_LOG_LEVEL"))
        cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    CLI::App app{
        "omnicalib: find the images of straight lines in fisheye and catadioptric images and "
        "calibrate the camera from them (cv::omnilines " OMNILINES_VERSION ")."};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("omnicalib ") + OMNILINES_VERSION);
    app.footer(
        "Exit codes: 0 success, 1 the job could not be done, 2 bad input.\n"
        "Run 'omnicalib COMMAND --help' for the options of one command.");
    // Top-level commands first, then nested ones under their parent group.
    for (const CommandEntry& entry : commandRegistry())
        if (entry.parent.empty()) entry.setup(app);
    for (const CommandEntry& entry : commandRegistry()) {
        if (entry.parent.empty()) continue;
        CLI::App* parent = nullptr;
        for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
            if (sub->get_name() == entry.parent) parent = sub;
        if (!parent) {
            parent = app.add_subcommand(entry.parent, "(see the commands below)");
            parent->require_subcommand(1);
        }
        entry.setup(*parent);
    }
    if (argc > 1 && argv[1][0] != '-') {
        std::string names;
        bool known = false;
        for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
            known = known || sub->get_name() == argv[1];
            names += (names.empty() ? "" : ", ") + sub->get_name();
        }
        if (!known) {
            std::fprintf(stderr, "omnicalib: error: unknown command '%s' (commands: %s)\n", argv[1],
                         names.c_str());
            return EXIT_BAD_INPUT;
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "omnicalib: error: %s\n", e.what());
        return EXIT_BAD_INPUT;
    } catch (const CliError& e) {
        std::fprintf(stderr, "omnicalib: error: %s\n", e.what());
        return e.code();
    } catch (const cv::Exception& e) {
        std::fprintf(stderr, "omnicalib: error: %s\n", e.err.c_str());
        return EXIT_FAILED;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "omnicalib: error: out of memory\n");
        return EXIT_FAILED;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "omnicalib: error: %s\n", e.what());
        return EXIT_FAILED;
    }
    return 0;
}
