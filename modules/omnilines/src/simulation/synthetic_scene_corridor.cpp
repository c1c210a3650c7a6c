// SPDX-License-Identifier: Apache-2.0
// Scene::corridor: the corridor of [BC §6.1, Fig. 11] with tiles, bands, doors and lights,
// canonical for seed 0 and varied by any other seed.
#include <cmath>

#include "opencv2/omnilines/synthetic_scene.hpp"

namespace cv {
namespace omnilines {

namespace {

// Face indices of Scene (order x = min, x = max, y = min, y = max, z = min, z = max).
enum { LEFT_WALL = 0, RIGHT_WALL = 1, BACK_WALL = 2, END_WALL = 3, FLOOR = 4, CEILING = 5 };

/** Grey levels of the canonical corridor. Neighbouring regions differ by >= 27 levels, so
    after the +-5 seeded jitter they still differ by >= 17 (light/ceiling: light only drops
    by up to 3, >= 18). */
struct Palette {
    double floorA = 88, floorB = 138, wall = 192, band = 148, door = 58, ceiling = 226, light = 252,
           endWall = 165, backWall = 52, backDoor = 225;
};

void requirePositive(double v, double lo, const char* what) {
    if (!(std::isfinite(v) && v >= lo))
        CV_Error_(Error::StsBadArg,
                  ("CorridorParams: %s must be finite and >= %g (got %g)", what, lo, v));
}

//! Door positions (left edges) along a wall of length L: a first offset, then mean spacing.
std::vector<double> doorPositions(double L, double first, double spacing, double width, bool vary,
                                  RNG& rng) {
    std::vector<double> y;
    double pos = first;
    while (pos + width < L - 0.8) {
        y.push_back(pos);
        pos += vary ? spacing * rng.uniform(0.6, 1.4) : spacing;
        if (pos < y.back() + width + 0.3) pos = y.back() + width + 0.3;
    }
    return y;
}

}  // namespace

Scene Scene::corridor(const CorridorParams& p) {
    requirePositive(p.width, 0.5, "width");
    requirePositive(p.height, 1.0, "height");
    requirePositive(p.length, 2.0, "length");
    requirePositive(p.tileSize, 0.0, "tileSize");
    requirePositive(p.doorWidth, 0.1, "doorWidth");
    requirePositive(p.doorHeight, 0.1, "doorHeight");
    requirePositive(p.doorSpacing, 0.2, "doorSpacing");
    if (p.doorHeight > 0.95 * p.height)
        CV_Error(Error::StsBadArg, "CorridorParams: doorHeight must be below 95 % of height");

    const bool vary = p.seed != 0;
    RNG rng(p.seed ? p.seed : 1);
    const auto scale = [&](double v, double rel) {
        return vary ? v * rng.uniform(1 - rel, 1 + rel) : v;
    };
    const auto grey = [&](double g) { return vary ? g + rng.uniform(-5.0, 5.0) : g; };

    const double W = scale(p.width, 0.15), H = scale(p.height, 0.1), L = scale(p.length, 0.15);
    const double tile = scale(p.tileSize, 0.2);
    const double doorH = std::min(scale(p.doorHeight, 0.03), 0.9 * H);
    const double doorW = std::min(scale(p.doorWidth, 0.12), 0.4 * L);

    const Palette base;
    Palette c;
    c.floorA = grey(base.floorA);
    c.floorB = grey(base.floorB);
    c.wall = grey(base.wall);
    c.band = grey(base.band);
    c.door = grey(base.door);
    c.ceiling = grey(base.ceiling);
    c.light = vary ? base.light - rng.uniform(0.0, 3.0) : base.light;
    c.endWall = grey(base.endWall);
    c.backWall = grey(base.backWall);
    c.backDoor = grey(base.backDoor);

    Scene s = box(Point3d(-W / 2, 0, 0), Point3d(W / 2, L, H),
                  {c.wall, c.wall, c.backWall, c.endWall, c.floorA, c.ceiling});
    s.faces_[LEFT_WALL].label = "left_wall";
    s.faces_[RIGHT_WALL].label = "right_wall";
    s.faces_[BACK_WALL].label = "back_wall";
    s.faces_[END_WALL].label = "end_wall";

    // Floor: a checkerboard of tiles, face coordinates (x, y).
    SceneFace& floor = s.faces_[FLOOR];
    if (tile > 0) {
        floor.tileSize = Size2d(tile, tile);
        floor.tileOrigin = Point2d(vary ? -W / 2 + rng.uniform(0.0, tile) : -W / 2, 0);
        floor.tileIntensity = c.floorB;
    }

    // Side walls, face coordinates (y, z): bands first, doors on top of them.
    for (int wall : {LEFT_WALL, RIGHT_WALL}) {
        SceneFace& f = s.faces_[wall];
        if (p.wallBands) {
            const double railZ = vary ? rng.uniform(0.75, 1.0) : 0.85;
            const double railH = vary ? rng.uniform(0.08, 0.2) : 0.15;
            f.patches.push_back({Rect2d(0, railZ, L, railH), c.band, "band"});
            const double topZ = doorH + (H - doorH) * (vary ? rng.uniform(0.3, 0.6) : 0.45);
            const double topH = std::min((H - topZ) * 0.6, vary ? rng.uniform(0.08, 0.2) : 0.12);
            f.patches.push_back({Rect2d(0, topZ, L, topH), c.band, "band"});
        }
        const double first = (wall == LEFT_WALL ? 0.5 : 1.0) * p.doorSpacing;
        const double start = vary ? first * rng.uniform(0.3, 1.0) : first;
        for (double y : doorPositions(L, start, p.doorSpacing, doorW, vary, rng)) {
            const double w = vary ? doorW * rng.uniform(0.9, 1.1) : doorW;
            f.patches.push_back({Rect2d(y, 0, w, doorH), c.door, "door"});
        }
    }

    // End wall (x, z): a double door in the middle; back wall: a white door off-centre.
    const double doubleW = std::min(2 * doorW * (vary ? rng.uniform(0.8, 1.0) : 0.9), 0.8 * W);
    s.faces_[END_WALL].patches.push_back({Rect2d(-doubleW / 2, 0, doubleW, doorH), c.door, "door"});
    const double backW = std::min(doorW, 0.4 * W);
    const double backX = vary ? rng.uniform(-W / 2 + 0.1, W / 2 - 0.1 - backW) : -0.45 * W;
    s.faces_[BACK_WALL].patches.push_back({Rect2d(backX, 0, backW, doorH), c.backDoor, "door"});

    // Ceiling (x, y): light panels along the centre line.
    if (p.ceilingLights) {
        const double lightW = std::min(0.6, 0.4 * W), lightL = std::min(1.2, 0.2 * L);
        const double spacing = vary ? rng.uniform(2.5, 4.0) : 3.0;
        for (double y = spacing / 2; y + lightL < L - 0.3; y += spacing)
            s.faces_[CEILING].patches.push_back(
                {Rect2d(-lightW / 2, y, lightW, lightL), c.light, "light"});
    }
    return s;
}

}  // namespace omnilines
}  // namespace cv
