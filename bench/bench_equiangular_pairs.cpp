// SPDX-License-Identifier: Apache-2.0
// Why the equiangular three-point solver (solver_three_points.cpp) looks for a pair of close
// roots hidden between two scan samples with its own golden-section search: it against NLopt's
// BOBYQA (solvers::HIDDEN_PAIR_NLOPT: bounded, from the dipping sample, stopped once the
// function crosses zero) in solveThreePointsEquiangular() itself, on random triples of points
// in [-600, 600]^2 (not necessarily on a line-image: any root counts, as in the test "every
// admissible root is found").
// Every root either returns is a verified sign change, so more roots is better. Measured: the
// roots found with each, the triples where the counts differ (and which found more), and the
// time per solver call (each triple solved by both in turn, first one, then the other). Seeded; a
// benchmark, never a test. Usage: bench_equiangular_pairs [--triples N]
#include <opencv2/omnilines/minimal_solvers.hpp>

#include "exp_detect_common.hpp"
#include "solvers/solver_common.hpp"

using namespace detect_exp;
using namespace cv::omnilines::solvers;

int main(int argc, char** argv) {
    const Args args(argc, argv);
    const int triples = std::max(1, args.getInt("triples", 200000));
    cv::RNG rng(2024);
    std::vector<LineImageCandidate> out;
    int roots[2] = {0, 0}, multi[2] = {0, 0}, moreWith[2] = {0, 0};
    double ms[2] = {0, 0};
    std::vector<cv::Point2d> pts(3);
    for (int t = 0; t < triples; ++t) {
        for (auto& p : pts) p = cv::Point2d(rng.uniform(-600.0, 600.0), rng.uniform(-600.0, 600.0));
        int n[2];
        // Alternate which goes first: the second call on a triple finds it in the cache.
        for (int i = 0; i < 2; ++i) {
            const int b = (i + t) % 2;
            setHiddenPairSearch(static_cast<HiddenPairSearch>(b));
            out.clear();
            const double t0 = nowMs();
            n[b] = solveThreePointsEquiangular(pts, &out);
            ms[b] += nowMs() - t0;
            roots[b] += n[b];
            multi[b] += n[b] > 1;
        }
        if (n[0] != n[1]) ++moreWith[n[1] > n[0]];
    }
    setHiddenPairSearch(HIDDEN_PAIR_GOLDEN);
    std::printf(
        "| search | triples | roots found | triples with 2+ roots | triples where it found more "
        "| us per call |\n|---|---|---|---|---|---|\n");
    const char* names[2] = {"golden section (own)", "NLopt BOBYQA"};
    for (int b = 0; b < 2; ++b)
        std::printf("| %s | %d | %d | %d | %d | %.3f |\n", names[b], triples, roots[b], multi[b],
                    moreWith[b], 1e3 * ms[b] / triples);
    return 0;
}
