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

/** @brief One face of the closed, axis-aligned scene box, with piecewise-constant intensity.

The face lies in the world plane X[axis] = offset. Its face coordinates (a, b) are the two other
world coordinates in increasing axis order: (y, z) for axis 0, (x, z) for axis 1, (x, y) for
axis 2. The intensity at (a, b) is that of the last patch containing it; outside every patch it
is a checkerboard of @p intensity (cells with i + j even) and @p tileIntensity (odd) when
tileSize is positive, with cell (i, j) = floor(((a, b) - tileOrigin) / tileSize), and the plain
@p intensity otherwise.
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
    CV_PROP_RW std::vector<ScenePatch> patches;  //!< painted on top, later ones on top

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
        equal and merged into maximal segments. */
    CV_WRAP std::vector<SceneSegment> boundarySegments() const;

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

/** @brief A rendered image and its ground truth. */
struct CV_EXPORTS_W_SIMPLE SyntheticImage {
    CV_PROP_RW Mat image;            //!< CV_8UC1, black outside the field of view
    CV_PROP_RW Mat fieldOfViewMask;  //!< CV_8UC1, 255 where any sub-pixel saw the scene
    CV_PROP_RW CameraModel camera;
    CV_PROP_RW Size imageSize;
    CV_PROP_RW CameraPose pose;
    CV_PROP_RW RenderParams params;
    CV_PROP_RW std::vector<SyntheticSegment> lines;  //!< every visible boundary line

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
the camera frame, its endpoints and the length and polylines of its visible image.
@throws cv::Exception if the size is empty, the pose is not a rotation, the viewpoint is not
inside the scene box, or a setting is out of range.
*/
CV_EXPORTS_W SyntheticImage renderSyntheticImage(const CameraModel& camera, Size imageSize,
                                                 const Scene& scene, const CameraPose& pose,
                                                 const RenderParams& params = RenderParams());

/** @brief r_vl = fraction x half of the image diagonal, the normalisation of
@cite BermudezCameo2015 §6.1 (fraction 1: the vanishing-line image passes through the corners). */
CV_EXPORTS_W double rvlForImage(Size imageSize, double fractionOfHalfDiagonal);

/** @brief Writes the ground truth as a FileStorage map body: model, r_vl (focal for
perspective), principal_point, hyper_focal (hyper), image_size, pose {rotation (row-major 3x3,
world-from-camera), position}, render (RenderParams), normal_convention, lines (a sequence of
maps with normal, p0, p1, p0_camera, p1_camera, image_length, chord_deviation, label). */
CV_EXPORTS void writeSyntheticTruth(FileStorage& fs, const SyntheticImage& truth);
/** @brief Reads what writeSyntheticTruth() wrote (image, mask and polylines stay empty).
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
