// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_SYNTHETIC_SCENE_HPP
#define OPENCV_OMNILINES_SYNTHETIC_SCENE_HPP

#include <opencv2/omnilines/camera_model.hpp>
#include <string>
#include <vector>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

/** @brief A painted rectangle on a face of the scene box (a door, a wall band, a ceiling
light): a region of constant intensity drawn on top of the face and of earlier patches. */
struct CV_EXPORTS_W_SIMPLE ScenePatch {
    CV_WRAP ScenePatch() {}
    CV_WRAP ScenePatch(Rect2d area_, double intensity_, const std::string& label_)
        : area(area_), intensity(intensity_), label(label_) {}
    CV_PROP_RW Rect2d area;           //!< in face coordinates (a, b), see SceneFace
    CV_PROP_RW double intensity = 0;  //!< grey level, 0..255
    CV_PROP_RW std::string label;     //!< what it is ("door", "band", "light", ...)
};

/** @brief A filled ellipse (or circle) painted on a face: a curved distractor (a stain, a sign,
a round lamp) whose outline is no line-image. Its points (a, b) satisfy
(q_x / semiAxes.width)^2 + (q_y / semiAxes.height)^2 < 1, q = Rot(-angle) ((a, b) - center). */
struct CV_EXPORTS_W_SIMPLE SceneEllipse {
    CV_WRAP SceneEllipse() {}
    CV_PROP_RW Point2d center;                 //!< in face coordinates (a, b), metres
    CV_PROP_RW Size2d semiAxes;                //!< along the rotated a and b directions, metres
    CV_PROP_RW double angleDegrees = 0;        //!< rotation from the a axis toward the b axis
    CV_PROP_RW double intensity = 0;           //!< grey level, 0..255
    CV_PROP_RW std::string label = "ellipse";  //!< "circle" or "ellipse"
};

/** @brief A cable painted on a face: a band of half-width @p halfWidth about the smooth curve
s = base - hang(t) + amplitude sin(2 pi (t - start) / wavelength + phase), t in [start, end],
with round caps at both ends. t is the face coordinate @p along (0: a, 1: b), s the other one;
hang(t) is the catenary hanging by @p sag below the chord between (start, base) and (end, base):
hang(t) = c (cosh(L / 2c) - cosh((t - m) / c)), m the middle, L = end - start, c such that
hang(m) = sag. The band is |s - curve(t)| < halfWidth sqrt(1 + curve'(t)^2) (normal width about
2 halfWidth where the curve turns slowly against it), plus the discs of radius halfWidth about the
two ends. */
struct CV_EXPORTS_W_SIMPLE SceneCable {
    CV_WRAP SceneCable() {}
    CV_PROP_RW int along = 0;            //!< 0: the cable runs along a; 1: along b
    CV_PROP_RW double start = 0;         //!< first value of the along coordinate, metres
    CV_PROP_RW double end = 0;           //!< last value (> start), metres
    CV_PROP_RW double base = 0;          //!< across coordinate of both ends of the chord, metres
    CV_PROP_RW double sag = 0;           //!< catenary sag at the middle, metres (0: no hanging)
    CV_PROP_RW double amplitude = 0;     //!< sinusoid amplitude, metres (0: none)
    CV_PROP_RW double wavelength = 1;    //!< sinusoid wavelength, metres
    CV_PROP_RW double phase = 0;         //!< sinusoid phase, radians
    CV_PROP_RW double halfWidth = 0.01;  //!< metres
    CV_PROP_RW double intensity = 0;     //!< grey level, 0..255
    CV_PROP_RW std::string label = "cable";
};

/** @brief One face of the closed, axis-aligned scene box, with piecewise-constant intensity.

The face lies in the world plane X[axis] = offset. Its face coordinates (a, b) are the two other
world coordinates in increasing axis order: (y, z) for axis 0, (x, z) for axis 1, (x, y) for
axis 2. The intensity at (a, b) is that of the last cable containing it, else of the last ellipse
containing it, else of the last patch containing it; outside every patch it is a checkerboard of
@p intensity (cells with i + j even) and @p tileIntensity (odd) when tileSize is positive, with
cell (i, j) = floor(((a, b) - tileOrigin) / tileSize), and the plain @p intensity otherwise.
Ellipses and cables are the curved distractors (Scene::addCurvedDistractors()): their outlines
are boundaries between intensities that are not straight lines.
*/
struct CV_EXPORTS_W_SIMPLE SceneFace {
    CV_WRAP SceneFace() {}
    CV_PROP_RW int axis = 0;                //!< 0, 1 or 2: the world axis the face is normal to
    CV_PROP_RW double offset = 0;           //!< the face is the plane X[axis] = offset
    CV_PROP_RW Rect2d extent;               //!< the face's bounds in face coordinates
    CV_PROP_RW double intensity = 128;      //!< base grey level
    CV_PROP_RW Size2d tileSize;             //!< checkerboard cell size; 0 for a plain face
    CV_PROP_RW Point2d tileOrigin;          //!< a corner of cell (0, 0)
    CV_PROP_RW double tileIntensity = 128;  //!< grey level of the odd checkerboard cells
    CV_PROP_RW std::string label;           //!< "floor", "ceiling", "left_wall", ...
    CV_PROP_RW std::vector<ScenePatch> patches;     //!< painted on top, later ones on top
    CV_PROP_RW std::vector<SceneEllipse> ellipses;  //!< painted over the patches
    CV_PROP_RW std::vector<SceneCable> cables;      //!< painted over the ellipses

    //! Grey level at face coordinates (a, b).
    CV_WRAP double intensityAt(Point2d ab) const;
};

/** @brief A straight 3D boundary between two different intensities of a Scene: a tile edge, a
band or door edge, a corner of the box. Lines of one face are merged into maximal segments. */
struct CV_EXPORTS_W_SIMPLE SceneSegment {
    CV_PROP_RW Point3d p0, p1;     //!< endpoints, world frame (metres)
    CV_PROP_RW std::string label;  //!< "tile", "band", "door", "light", "corner", ...
};

/** @brief Size, layout and seeded variation of Scene::corridor().

World frame of the corridor: x across (to the right when looking down the corridor), y along
the corridor, z up; the corridor is the box [-width/2, width/2] x [0, length] x [0, height].
With seed 0 the corridor is exactly the one these defaults describe; any other seed varies the
sizes (about +-15 %), the door positions and widths, the band heights and the grey levels
(+-5), so that different seeds give different but plausible corridors. Neighbouring regions
always differ by at least 17 grey levels.
*/
struct CV_EXPORTS_W_SIMPLE CorridorParams {
    CV_WRAP CorridorParams() {}
    CV_PROP_RW double width = 2.2;         //!< metres
    CV_PROP_RW double height = 2.7;        //!< metres
    CV_PROP_RW double length = 24.0;       //!< metres
    CV_PROP_RW double tileSize = 0.6;      //!< floor tile edge, metres (0: plain floor)
    CV_PROP_RW double doorWidth = 0.9;     //!< metres
    CV_PROP_RW double doorHeight = 2.05;   //!< metres
    CV_PROP_RW double doorSpacing = 6.0;   //!< mean distance between doors on one wall, metres
    CV_PROP_RW bool wallBands = true;      //!< a chair-rail band and a band under the ceiling
    CV_PROP_RW bool ceilingLights = true;  //!< rectangular light panels along the ceiling
    CV_PROP_RW uint64 seed = 0;            //!< 0: the canonical corridor; else seeded variation
};

/** @brief What Scene::addCurvedDistractors() paints: filled circles and ellipses of many sizes
and contrasts, and cables, on every face.

Each face of area A (square metres) gets floor(density A + u) shapes, u uniform in [0, 1), each
a cable with probability cableShare and otherwise a circle (half of them) or an ellipse (axis
ratio 1.3-3, any orientation). Sizes are log-uniform: radii (semi-major axes) in [minRadius,
maxRadius]; cable half-widths in [minCableHalfWidth, maxCableHalfWidth]. On a vertical face a
cable hangs as a catenary between two hooks at the same height (span 1.5-5 m, sag 3-25 % of the
span); on the floor and the ceiling it snakes as a sinusoid along the longer face coordinate
(length 2-8 m, amplitude 0.05-0.35 m, wavelength 1-4 m). Every shape lies inside its face, at
least 1 cm from its edges, so the box edges are never covered. Its grey level differs from the
one under its centre (before any distractor) by a contrast uniform in [minContrast, maxContrast],
darker or lighter at random (the other way when that leaves [8, 247]). Same seed, same shapes.
*/
struct CV_EXPORTS_W_SIMPLE CurvedDistractorParams {
    CV_WRAP CurvedDistractorParams() {}
    CV_PROP_RW double density = 0.5;              //!< shapes per square metre of every face
    CV_PROP_RW double cableShare = 0.12;          //!< probability that a shape is a cable
    CV_PROP_RW double minRadius = 0.03;           //!< metres
    CV_PROP_RW double maxRadius = 0.45;           //!< metres
    CV_PROP_RW double minCableHalfWidth = 0.004;  //!< metres
    CV_PROP_RW double maxCableHalfWidth = 0.015;  //!< metres
    CV_PROP_RW double minContrast = 12;           //!< grey levels
    CV_PROP_RW double maxContrast = 80;           //!< grey levels
    CV_PROP_RW uint64 seed = 1;                   //!< seed of the shapes
};

/** @brief A closed axis-aligned box seen from inside, its six faces painted with
piecewise-constant intensities: the scene of @cite BermudezCameo2015 §6.1 (Fig. 11).

Every boundary between two different intensities is a straight 3D line (a patch or tile edge
inside a face, or an edge of the box), which is what renderSyntheticImage() reports as ground
truth. Faces are stored in the order x = min, x = max, y = min, y = max, z = min, z = max.
*/
class CV_EXPORTS_W_SIMPLE Scene {
  public:
    //! An empty scene; use box() or corridor().
    CV_WRAP Scene() {}
    /** @brief A box with plain faces of the given grey levels (six values, face order above).
        @throws cv::Exception if the box is empty or not finite. */
    CV_WRAP static Scene box(Point3d boxMin, Point3d boxMax,
                             const std::vector<double>& faceIntensities);
    //! The corridor of @cite BermudezCameo2015 Fig. 11: tiled floor, walls with bands and
    //! doors, ceiling with lights, end walls with doors.
    CV_WRAP static Scene corridor(const CorridorParams& params = CorridorParams());

    CV_WRAP Point3d boxMin() const { return boxMin_; }
    CV_WRAP Point3d boxMax() const { return boxMax_; }
    //! The six faces (order x = min, x = max, y = min, y = max, z = min, z = max).
    CV_WRAP const std::vector<SceneFace>& faces() const { return faces_; }
    //! Mutable access, to paint more patches; the box itself does not change.
    std::vector<SceneFace>& faces() { return faces_; }

    //! True if @p point is inside the box, at least @p margin from every face.
    CV_WRAP bool contains(Point3d point, double margin = 0) const;
    /** @brief First surface hit by the ray origin + t dir (origin inside the box, t > 0).
        @param t distance along @p dir (in units of |dir|).
        @param face index of the face hit.
        @param intensity grey level at the hit point.
        @return false if the origin is not inside the box or dir is zero. */
    CV_WRAP bool castRay(Point3d origin, Vec3d dir, CV_OUT double& t, CV_OUT int& face,
                         CV_OUT double& intensity) const;
    /** @brief Every straight boundary between two different intensities: patch and tile edges
        inside faces and the box edges, split where the intensities on the two sides become
        equal (a distractor covering it) and merged into maximal segments. */
    CV_WRAP std::vector<SceneSegment> boundarySegments() const;
    /** @brief Paints seeded curved distractors (see CurvedDistractorParams) on every face, over
        what is there; a second call adds more.
        @throws cv::Exception if the scene is empty or a setting is out of range. */
    CV_WRAP void addCurvedDistractors(const CurvedDistractorParams& params);

  private:
    Point3d boxMin_, boxMax_;
    std::vector<SceneFace> faces_;
};

/** @brief Where the camera is and how it is turned: world-from-camera rotation and viewpoint.

A world point X has camera coordinates R^T (X - position); the columns of R are the camera's
x (right), y (down) and z (optical / revolution axis) directions in the world frame.
*/
struct CV_EXPORTS_W_SIMPLE CameraPose {
    CV_WRAP CameraPose() : rotation(Matx33d::eye()) {}
    CV_WRAP CameraPose(const Matx33d& rotation_, const Vec3d& position_)
        : rotation(rotation_), position(position_) {}
    CV_PROP_RW Matx33d rotation;  //!< world-from-camera, orthonormal, det +1
    CV_PROP_RW Vec3d position;    //!< the viewpoint, world frame (metres)

    //! Camera coordinates of a world point.
    CV_WRAP Vec3d toCamera(const Vec3d& worldPoint) const;
    //! World direction of a camera-frame direction.
    CV_WRAP Vec3d directionToWorld(const Vec3d& cameraDirection) const;

    /** @brief Camera axis along the corridor (+y), image x to the right, image y down.
        @param scene the corridor (world frame of CorridorParams).
        @param alongFraction position along the corridor as a fraction of its length.
        @param heightMetres height of the viewpoint above the floor. */
    CV_WRAP static CameraPose alongCorridor(const Scene& scene, double alongFraction = 0.2,
                                            double heightMetres = 1.45);
    /** @brief Camera axis vertical, looking up (@p up) or down, image y along the corridor. */
    CV_WRAP static CameraPose vertical(const Scene& scene, double alongFraction = 0.5,
                                       double heightMetres = 0.9, bool up = true);

    /** @brief A random perturbation of this pose as in @cite BermudezCameo2015 §6.1: a
        rotation by a vector of three N(0, rotationSigmaDegrees) angles about the camera axes and
        a N(0, positionSigma) shift per world axis (each truncated at 2.5 sigma), the position
        then clamped to stay 0.1 m inside @p scene. Same seed, same pose. */
    CV_WRAP CameraPose perturbed(const Scene& scene, double rotationSigmaDegrees,
                                 double positionSigma, uint64 seed) const;
};

//! The preset views of renderSyntheticImage() callers (see CameraPose).
enum SyntheticView {
    VIEW_CORRIDOR = 0,  //!< camera axis along the corridor: CameraPose::alongCorridor()
    VIEW_VERTICAL = 1   //!< camera axis vertical, looking up: CameraPose::vertical()
};

//! The pose of a preset view with default placement.
CV_EXPORTS_W CameraPose presetPose(const Scene& scene, int view);

/** @brief Motion of a camera walking down the corridor: forward translation with small,
smooth oscillating rotations and sway (a hand-held or robot-mounted camera). */
struct CV_EXPORTS_W_SIMPLE CorridorMotion {
    CV_WRAP CorridorMotion() {}
    CV_PROP_RW double stepMetres = 0.04;  //!< forward motion per frame (1.2 m/s at 30 fps)
    CV_PROP_RW double yawDegrees = 4;     //!< amplitude of the rotation about camera y
    CV_PROP_RW double pitchDegrees = 2;   //!< amplitude of the rotation about camera x
    CV_PROP_RW double rollDegrees = 1.5;  //!< amplitude of the rotation about camera z
    CV_PROP_RW double swayMetres = 0.08;  //!< amplitude of the sideways motion
    CV_PROP_RW double bobMetres = 0.02;   //!< amplitude of the vertical motion
    CV_PROP_RW double periodFrames = 90;  //!< period of the oscillations, frames
    CV_PROP_RW uint64 seed = 1;           //!< phases of the oscillations
};

/** @brief Poses of @p frames frames starting at @p start and moving along +y of the corridor.
The forward motion stops 0.5 m before the end wall (later frames keep oscillating in place).
@throws cv::Exception if frames < 1 or a setting is not finite. */
CV_EXPORTS_W std::vector<CameraPose> corridorTrajectory(
    const Scene& scene, const CameraPose& start, int frames,
    const CorridorMotion& motion = CorridorMotion());

/** @brief Settings of renderSyntheticImage(). */
struct CV_EXPORTS_W_SIMPLE RenderParams {
    CV_WRAP RenderParams() {}
    /** K: each pixel is the mean of K x K sub-pixel rays (box filter anti-aliasing), 1..16. */
    CV_PROP_RW int supersampling = 4;
    /** Supersample only the pixels whose four corner rays do not all see the same region
        (same face, patch and tile cell); the others are uniform and take that region's grey
        level. About 8x faster at K = 4; the same result as full supersampling except where a
        detail thinner than a pixel passes between the corners (far doors and lights near the
        vanishing point of a corridor view). For sequences; off by default. */
    CV_PROP_RW bool adaptive = false;
    /** Field-of-view limit: rays with elevation above this are black; 0 means the model's
        maxElevation(). */
    CV_PROP_RW double maxElevationDegrees = 0;
    //! If > 0, pixels farther than this from the principal point are black (image circle).
    CV_PROP_RW double imageCircleRadius = 0;
    //! Standard deviation of the additive Gaussian noise, grey levels (inside the field of view).
    CV_PROP_RW double noiseSigma = 2.0;
    //! If > 0, Gaussian blur of this sigma (pixels) before the noise (lens blur).
    CV_PROP_RW double blurSigma = 0;
    CV_PROP_RW uint64 noiseSeed = 1;  //!< seed of the noise; same seed, same image
    /** Largest distance between consecutive points of the ground-truth polylines, pixels;
        the image lengths are measured on these polylines. */
    CV_PROP_RW double truthStepPixels = 0.5;

    /** @brief What real optics add about the principal point (all off by default).

        Rim band: a bright ring just inside the field-of-view circle of radius R
        (renderFieldOfViewRadius()), over radii [R (1 - rimBandWidth), R]; over the inner
        rimBandSoftness share of its width it fades in from the scene (smoothstep), then it is
        the flat grey level rimBandIntensity up to R, where the field of view ends.

        Reflection (for catadioptric models): the camera's own dark reflection, a disc of radius
        Rd = reflectionRadius r_vl about the principal point at grey level reflectionIntensity
        (its edge blurred over 2 px), surrounded by a lighter halo ring of grey level
        haloIntensity out to Rd (1 + haloWidth), whose outer half fades into the scene.

        Both are painted before the blur and the noise, on every sub-pixel sample. The scene is
        hidden where their weight is >= 0.9 (less than a tenth of its contrast left): the ground
        truth excludes those pixels. */
    CV_PROP_RW bool rimBand = false;
    CV_PROP_RW double rimBandWidth = 0.04;       //!< fraction of the field-of-view radius R
    CV_PROP_RW double rimBandSoftness = 0.5;     //!< inner share of the band that fades in
    CV_PROP_RW double rimBandIntensity = 235;    //!< grey level
    CV_PROP_RW bool reflection = false;          //!< the camera's reflection and its halo
    CV_PROP_RW double reflectionRadius = 0.15;   //!< disc radius, fraction of r_vl
    CV_PROP_RW double reflectionIntensity = 30;  //!< grey level of the disc
    CV_PROP_RW double haloWidth = 0.4;           //!< halo width, fraction of the disc radius
    CV_PROP_RW double haloIntensity = 190;       //!< grey level of the halo

    void read(const FileNode& node);
    void write(FileStorage& fs) const;
};

/** @brief Ground truth of one visible 3D line of a rendered image.

Sign convention of the normal: n = (P0 x P1) / |P0 x P1| with P0, P1 the endpoints in the
camera frame, so n^T x = 0 for the ray x of every point of the line @cite BermudezCameo2015 §3.
*/
struct CV_EXPORTS_W_SIMPLE SyntheticSegment {
    CV_PROP_RW Vec3d normal;                //!< unit plane normal, camera frame
    CV_PROP_RW Point3d p0, p1;              //!< endpoints, world frame (metres)
    CV_PROP_RW Point3d p0Camera, p1Camera;  //!< endpoints, camera frame (metres)
    /** Length in pixels of the visible part of the projected curve: inside the image, inside
        the field of view (RenderParams) and not occluded (the sample's ray first hits the
        segment itself). */
    CV_PROP_RW double imageLength = 0;
    /** Largest distance, pixels, of the visible curve from the chord of its visible piece (the
        maximum over pieces): 0 for a straight line-image. */
    CV_PROP_RW double chordDeviation = 0;
    CV_PROP_RW std::string label;  //!< as SceneSegment::label
    /** The visible pieces of the curve, points at most RenderParams::truthStepPixels apart
        (pixel coordinates). Not stored in the ground-truth file. */
    CV_PROP_RW std::vector<std::vector<Point2d> > imagePolylines;
};

/** @brief Ground truth of one curved boundary that is not the image of a straight line: the
outline of a painted distractor (SceneEllipse, SceneCable) or an edge of the optics about the
principal point (RenderParams). A line-image a detector reports on one is a false positive. */
struct CV_EXPORTS_W_SIMPLE SyntheticDistractor {
    /** "circle", "ellipse", "cable" (painted); "rim" (the inner edge of the rim band, at the middle
        of its fade), "fov" (the field-of-view circle, whenever it is bounded), "reflection" (the
        edge of the dark disc), "halo" (the middle of the halo's outer fade). */
    CV_PROP_RW std::string label;
    CV_PROP_RW int face = -1;      //!< face index of a painted shape; -1 for the optics
    CV_PROP_RW int index = -1;     //!< index in that face's ellipses or cables; -1 for the optics
    CV_PROP_RW double radius = 0;  //!< optics: radius about the principal point, pixels
    CV_PROP_RW double imageLength = 0;  //!< length of the visible outline, pixels
    //! The visible pieces of the outline (pixel coordinates), as SyntheticSegment's.
    CV_PROP_RW std::vector<std::vector<Point2d> > imagePolylines;
};

/** @brief A rendered image and its ground truth. */
struct CV_EXPORTS_W_SIMPLE SyntheticImage {
    CV_PROP_RW Mat image;            //!< CV_8UC1, black outside the field of view
    CV_PROP_RW Mat fieldOfViewMask;  //!< CV_8UC1, 255 where any sub-pixel saw the scene
    /** CV_8UC1, 255 where the scene shows: the field of view minus the pixels whose centre the
        rim band or the reflection hides (weight >= 0.9). Equal to fieldOfViewMask without them. */
    CV_PROP_RW Mat sceneMask;
    CV_PROP_RW CameraModel camera;
    CV_PROP_RW Size imageSize;
    CV_PROP_RW CameraPose pose;
    CV_PROP_RW RenderParams params;
    CV_PROP_RW std::vector<SyntheticSegment> lines;  //!< every visible boundary line
    //! Every visible curved boundary that is not a line (distractors, optics).
    CV_PROP_RW std::vector<SyntheticDistractor> distractors;

    /** @brief Indices of the "long, curved" ground-truth lines, those a line-image detector is
        expected to find and that carry calibration information: imageLength >= minLengthPixels
        and chordDeviation >= minChordDeviationPixels (a radial or perspective line-image is
        straight and has deviation 0). */
    CV_WRAP std::vector<int> longCurvedLines(double minLengthPixels = 100,
                                             double minChordDeviationPixels = 5) const;
    //! r_vl of the ground truth (the camera's).
    CV_WRAP double rvl() const { return camera.rvl(); }
};

/** @brief Renders a grey image of @p scene seen by @p camera from @p pose, with ground truth.

For every pixel, K x K sub-pixel positions are back-projected (CameraModel::pixelToRay,
tabulated over the radius and interpolated: within 1e-5 px of the exact ray) and intersected
with the scene; the pixel is the mean grey level (step edges between surfaces, anti-aliased by
the box filter; pixel (u, v) covers [u - 0.5, u + 0.5] x [v - 0.5, v + 0.5]). Rays outside the
model's domain, above the field-of-view limit or outside the image circle are black. Then the
optional blur and the seeded Gaussian noise are applied inside the field of view, and the result is
rounded to 8 bits. Rows are rendered in parallel (cv::parallel_for_); the result does not depend on
the thread count.

Ground truth: for every Scene::boundarySegments() line with a visible part, its plane normal in
the camera frame, its endpoints and the length and polylines of its visible image; for every
curved distractor (SceneEllipse, SceneCable) and every optics edge with a visible part, its
outline (SyntheticDistractor). The optics (RenderParams) are painted on the sub-pixel samples
before the blur; where they hide the scene, no ground truth is visible.
@throws cv::Exception if the size is empty, the pose is not a rotation, the viewpoint is not
inside the scene box, a setting is out of range, a distractor is invalid, or the rim band is
asked for with an unbounded field of view.
*/
CV_EXPORTS_W SyntheticImage renderSyntheticImage(const CameraModel& camera, Size imageSize,
                                                 const Scene& scene, const CameraPose& pose,
                                                 const RenderParams& params = RenderParams());

/** @brief Radius (pixels, about the principal point) where the field of view of a render ends:
the image of RenderParams::maxElevationDegrees (0: the model's maxElevation()), or
imageCircleRadius when that is smaller; +infinity when both are unbounded (para,
stereographic without a limit). The rim band lies just inside it. */
CV_EXPORTS_W double renderFieldOfViewRadius(const CameraModel& camera, const RenderParams& params);

/** @brief Tolerances of evaluateLineImages(), the rule that decides whether a reported
line-image is the image of a true line of the scene. */
struct CV_EXPORTS_W_SIMPLE TruthMatchParams {
    CV_WRAP TruthMatchParams() {}
    //! An inlier is on a truth curve when it is this close to its visible polyline, pixels.
    CV_PROP_RW double maxPixelDistance = 1.5;
    //! A match needs this share of the inliers on the curves of one truth plane.
    CV_PROP_RW double minInlierFraction = 0.8;
    //! ...and a normal within this angle of that truth line's normal, degrees.
    CV_PROP_RW double maxNormalAngleDegrees = 2.0;
    //! Truth lines whose planes are this close are one line-image (a band cut by a door).
    CV_PROP_RW double planeGroupDegrees = 0.25;
    //! Expected lines (recall): at least this long inside the shrunk scene area, pixels...
    CV_PROP_RW double minLengthPixels = 100;
    //! ...with a visible piece at least this far from its chord, pixels (so curved)...
    CV_PROP_RW double minChordDeviationPixels = 5;
    //! ...measured on the parts farther than this from the border of sceneMask and the image.
    CV_PROP_RW int borderMarginPixels = 8;
    //! A match finds an expected line when min(this, half its inliers) lie on that line.
    CV_PROP_RW int minInliersOnLine = 10;
};

//! How one reported line-image compares with the ground truth (evaluateLineImages()).
struct CV_EXPORTS_W_SIMPLE LineImageMatch {
    //! The truth line (index in SyntheticImage::lines) it is the image of; -1: a false positive.
    CV_PROP_RW int line = -1;
    //! Angle between its normal and the normal of the truth line its inliers cover most, degrees
    //! (NaN when no inlier is on a truth line).
    CV_PROP_RW double normalErrorDegrees = 0;
    //! Share of its inliers on the curves of its best truth plane.
    CV_PROP_RW double onTruthFraction = 0;
    //! For a false positive: the distractor (index in SyntheticImage::distractors) that holds
    //! most of its inliers (at least half), else -1.
    CV_PROP_RW int distractor = -1;
};

//! Precision and recall of a set of reported line-images against a render's ground truth.
struct CV_EXPORTS_W_SIMPLE TruthEvaluation {
    CV_PROP_RW std::vector<LineImageMatch> matches;  //!< one per reported line-image
    CV_PROP_RW int truePositives = 0;                //!< reported line-images with line >= 0
    //! The truth lines a detector should find (long, curved, inside the shrunk scene area).
    CV_PROP_RW std::vector<int> expectedLines;
    //! For each expected line, 1 if a true positive has inliers on it (see TruthMatchParams).
    CV_PROP_RW std::vector<uchar> expectedFound;
    //! truePositives / reported; NaN when nothing was reported.
    CV_WRAP double precision() const;
    //! Found / expected; NaN when nothing was expected.
    CV_WRAP double recall() const;
};

/** @brief Decides for each reported line-image (plane normal, sign free, and its inlier pixels)
whether it is the image of a true 3D line of a render, and which expected lines were found.

A reported line-image is the image of a true line when at least minInlierFraction of its inliers
lie within maxPixelDistance of the visible curves of one truth plane (the truth lines grouped by
planeGroupDegrees) and its normal is within maxNormalAngleDegrees of the normal of the line of
that plane that holds most of its inliers; it is then matched to that line (when several planes
hold enough of the inliers, short curves meeting, the one with the closest normal counts).
Otherwise it is a false positive, attributed to a distractor when at least half of its inliers
lie within maxPixelDistance of that distractor's outline. An expected line is found when a matched
line-image of its plane has at least min(minInliersOnLine, half its inliers) on it.
@param truth a render from renderSyntheticImage() (with its polylines and sceneMask).
@throws cv::Exception if the sizes of @p normals and @p inliers differ or @p truth has no
sceneMask (a truth read from a file). */
CV_EXPORTS_W TruthEvaluation
evaluateLineImages(const SyntheticImage& truth, const std::vector<Vec3d>& normals,
                   const std::vector<std::vector<Point2f> >& inliers,
                   const TruthMatchParams& params = TruthMatchParams());

/** @brief r_vl = fraction x half of the image diagonal, the normalisation of
@cite BermudezCameo2015 §6.1 (fraction 1: the vanishing-line image passes through the corners). */
CV_EXPORTS_W double rvlForImage(Size imageSize, double fractionOfHalfDiagonal);

/** @brief Writes the ground truth as a FileStorage map body: model, r_vl (focal for
perspective), principal_point, hyper_focal (hyper), image_size, pose {rotation (row-major 3x3,
world-from-camera), position}, render (RenderParams), normal_convention, lines (a sequence of
maps with normal, p0, p1, p0_camera, p1_camera, image_length, chord_deviation, label),
distractors (a sequence of maps with label, face, index, radius, image_length). */
CV_EXPORTS void writeSyntheticTruth(FileStorage& fs, const SyntheticImage& truth);
/** @brief Reads what writeSyntheticTruth() wrote (images, masks and polylines stay empty; a file
without distractors, from before they existed, reads with none).
@throws cv::Exception naming a missing or invalid field. */
CV_EXPORTS SyntheticImage readSyntheticTruth(const FileNode& node);
//! Writes the ground truth to a YAML/JSON/XML file (by extension).
CV_EXPORTS_W void saveSyntheticTruth(const std::string& path, const SyntheticImage& truth);
//! Reads a ground-truth file written by saveSyntheticTruth().
CV_EXPORTS_W SyntheticImage loadSyntheticTruth(const std::string& path);

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
