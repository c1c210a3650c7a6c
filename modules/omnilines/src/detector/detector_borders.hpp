// SPDX-License-Identifier: Apache-2.0
// The borders of an omnidirectional image about its principal point: the outer border (the lens
// circle of a fisheye, the mirror rim of a catadioptric camera) and the inner occlusion (the
// camera's own reflection in its mirror). Both are circles about (nearly) the principal point,
// often the strongest edges of the image, and a line-image fitted to them votes for r_vl = their
// radius; they must never feed the detector (DESIGN.md, "Real images").
#ifndef OMNILINES_SRC_DETECTOR_BORDERS_HPP
#define OMNILINES_SRC_DETECTOR_BORDERS_HPP

#include <opencv2/core.hpp>
#include <vector>

namespace cv {
namespace omnilines {
namespace detection {

//! A circle of edge pixels about (nearly) the principal point.
struct BorderCircle {
    Point2d centre;
    double radius = 0;
    //! Share of the in-frame azimuths (1 deg bins) with an edge pixel on the circle whose
    //! gradient is along the circle's normal.
    double coverage = 0;
    //! +1 when the image is brighter inside the circle, -1 when darker.
    int polarity = 0;
    //! Share of in-frame azimuths with a non-circular edge pixel in a thin annulus just outside
    //! and just inside the circle: the scene's texture on either side.
    double textureOutside = 0, textureInside = 0;
};

//! What findImageBorders() found.
struct ImageBorders {
    std::vector<BorderCircle> circles;  //!< every circle found, by increasing radius
    int outer = -1;                     //!< index of the outer border in circles, or -1
    int inner = -1;                     //!< index of the inner occlusion in circles, or -1
    const BorderCircle* outerCircle() const { return outer >= 0 ? &circles[outer] : nullptr; }
    const BorderCircle* innerCircle() const { return inner >= 0 ? &circles[inner] : nullptr; }
};

/** @brief The outer border and the inner occlusion of an image from its edges.

1. The common centre of the circles: every edge pixel votes along its gradient line (both ways)
   into an accumulator over a window about @p centreGuess (the Hough transform of circles with
   the radius eliminated); circles about one centre pile their votes up there, lines do not.
2. At that centre, the radii at which edge pixels with a radial gradient cover a large share of
   the in-frame azimuths; each is refined by a geometric circle fit (centre and radius).
3. Classification by what lies on either side: the outer border is where the scene ends, the
   smallest large circle with texture inside and none in a band outside it (a dark surround,
   the black ring of a mirror mount; a bright rim band inside a lens circle makes its own inner
   edge the border); the inner occlusion is the largest small circle with no texture inside.

@param edges 8-bit Canny edges (non-zero = edge) of the image.
@param gradX, gradY 16-bit Sobel gradients of the same (blurred) image.
@param centreGuess where the principal point is believed to be (the image centre or a given
       point); the centre is searched within 15 % of the image's shorter side of it.
@param[out] borders the circles; outer and inner are -1 where there is none (a full-frame
       fisheye has no outer border, a dioptric camera no inner occlusion). */
void findImageBorders(const Mat& edges, const Mat& gradX, const Mat& gradY, Point2d centreGuess,
                      ImageBorders& borders);

}  // namespace detection
}  // namespace omnilines
}  // namespace cv

#endif
