// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// vsrSignCorrelationTracker: the sign-of-DoG correlation tracker as a ViSP tracker.
///
/// It speaks ViSP's tracker vocabulary (vpDot2, vpMeNurbs, ...): initTracking() at a designated
/// pixel, track() every frame, getCog(), display(); loss throws
/// vpTrackingException::featureLostError. A control loop that must not throw calls trackFrame()
/// instead, which returns the state (tracking, weak, lost, searching) with the position. The
/// library never blocks on a click and never opens a window.
///
/// \code
///   #include <vsrover/track/sign_correlation_tracker.h>
///
///   vsrSignCorrelationTracker tracker;               // default options (TrackerOptions{})
///   tracker.setCameraParameters(cam);                // p then holds normalised (x, y, 1)
///   tracker.initTracking(I, vpImagePoint(240, 320)); // (row i, column j) the operator clicked
///   for (;;) {
///     grab(I);
///     tracker.setMotionHint(du, dv);                 // optional: pan-tilt/base motion (pixels)
///     const vsr::TrackResult r = tracker.trackFrame(I);   // or track(I), which throws on loss
///     if (r.state == vsr::TrackState::kSearching) pointHeadAt(tracker.getSearchTarget());
///     vpImagePoint cog = tracker.getCog();           // sub-pixel, full resolution
///   }
/// \endcode
/// A complete program: libvsrover/track/examples/track_example.cpp (built in CI).
///
/// How it works (docs/tracker.md has the measurements):
/// - Coarse level: the paper's correlator (camera image area-averaged to 128x120, DoG 10/14,
///   sign bits, 32x32 template, XOR/popcount). Searched in a window around the predicted
///   position, then the whole image when that fails.
/// - Foveal level: a 32x32 template searched around the coarse result at a finer resolution
///   (full resolution, or the finest at which the patch has texture), for sub-pixel position
///   while the feature is small; its resolution follows the feature's scale as it nears, and the
///   coarse result stands in when it fails.
/// - Templates are resampled from stored grey patches for any roll and scale (area-averaged
///   sampling), so a roll estimate from the chassis (setRollHint()), a range ratio from stereo
///   (setDepth() / setScaleHint()) or a bank search when the score decays keeps them aligned
///   with the image.
/// - Refresh (default: on score decay or scale/roll change) takes the new template from the
///   current image at a position measured against the original designation (anchored).
/// - Loss: after lossCount misses the state is kLost, then kSearching with an expanding search
///   pattern (getSearchTarget()) until a whole-image search re-acquires the target.
///
/// Coordinates: pixel centres at integers, x = column (vpImagePoint::get_j()), y = row
/// (get_i()). Roll is that of the image content, counter-clockwise on screen positive.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpColor.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpImagePoint.h>
#include <visp3/core/vpRGBa.h>
#include <visp3/core/vpTracker.h>

#include "vsrover/core/geometry.h"
#include "vsrover/core/image.h"
#include "vsrover/track/track_result.h"
#include "vsrover/track/tracker_options.h"

/// The sign-correlation tracker (ViSP naming, global namespace like ViSP's trackers).
///
/// Not thread-safe; one instance per tracked feature. Copying is disabled (it holds image
/// buffers); moving is allowed.
class vsrSignCorrelationTracker : public vpTracker {
 public:
  using Options = vsr::TrackerOptions;

  /// \throws vsr::InvalidArgument when \p options do not validate.
  explicit vsrSignCorrelationTracker(const Options& options = Options{});
  ~vsrSignCorrelationTracker() override;
  vsrSignCorrelationTracker(const vsrSignCorrelationTracker&) = delete;
  vsrSignCorrelationTracker& operator=(const vsrSignCorrelationTracker&) = delete;
  vsrSignCorrelationTracker(vsrSignCorrelationTracker&&) noexcept;
  vsrSignCorrelationTracker& operator=(vsrSignCorrelationTracker&&) noexcept;

  /// Replaces the options; forgets the designation (state kIdle).
  /// \throws vsr::InvalidArgument when they do not validate.
  void setOptions(const Options& options);
  [[nodiscard]] const Options& getOptions() const;

  /// Camera intrinsics: from now on p holds the normalised coordinates (x, y, 1) of the
  /// position, like vpPoint, and cP is filled when a depth is known. Without them p is left at
  /// (0, 0, 1) and getCog() (pixels) is the output.
  void setCameraParameters(const vpCameraParameters& cam);
  [[nodiscard]] bool hasCameraParameters() const;

  /// Depth Z (metres, > 0) of the feature, e.g. from stereo range: fills cP = (x Z, y Z, Z) and
  /// sets cPAvailable (with camera parameters). A depth given at or before designation is the
  /// reference; later depths set the scale hint Z0 / Z (the template is magnified by the range
  /// ratio, as on MER). \throws vsr::InvalidArgument when Z is not finite and positive.
  void setDepth(double Z);

  /// Designates the feature at \p ip (full-resolution pixel, sub-pixel allowed) of \p I and
  /// builds its templates. Resets the state to kTracking, the scale to 1 and the roll to 0 (or the
  /// current roll hint).
  /// \throws vsr::SizeError when the template does not fit around \p ip or the image is too small,
  /// vsr::InvalidArgument when the patch has too little texture (the message says which measure
  /// failed and by how much).
  void initTracking(const vpImage<unsigned char>& I, const vpImagePoint& ip);
  /// Same for a plain grey view (x = column, y = row).
  void initTracking(const vsr::GrayView& image, vsr::Point2d position);

  /// Tracks the feature in \p I (same size as the designation image).
  /// \throws vpTrackingException (featureLostError) when the resulting state is kLost or
  /// kSearching; vsr::InvalidArgument before initTracking(); vsr::SizeError for an image of
  /// another size.
  void track(const vpImage<unsigned char>& I);

  /// Tracks without throwing on loss (for control loops): returns the cycle's result.
  /// \throws only on programming errors (not initialised, wrong image size).
  vsr::TrackResult trackFrame(const vpImage<unsigned char>& I);
  vsr::TrackResult trackFrame(const vsr::GrayView& image);

  /// Position (full resolution, sub-pixel) of the last cycle.
  [[nodiscard]] vpImagePoint getCog() const;
  /// Normalised score of the last cycle (see TrackResult::score).
  [[nodiscard]] double getScore() const;
  [[nodiscard]] vsr::TrackState getState() const;
  /// Estimated magnification relative to the designation.
  [[nodiscard]] double getScale() const;
  /// Estimated roll relative to the designation, degrees.
  [[nodiscard]] double getRoll() const;
  /// The whole result of the last cycle.
  [[nodiscard]] const vsr::TrackResult& getResult() const;
  /// What designation found (texture, ambiguity, foveal level).
  [[nodiscard]] const vsr::DesignationReport& getDesignation() const;

  /// Image displacement (pixels) of the feature expected between the last frame and the next one
  /// from the vehicle's own motion (pan-tilt and base odometry); used for the next cycle only,
  /// on top of the tracker's own constant-velocity prediction. Also moves the last known
  /// position while searching.
  void setMotionHint(double du, double dv);
  /// Roll of the image content relative to the designation (degrees, counter-clockwise on screen)
  /// from the chassis attitude; the tracker then uses it instead of searching for roll, until
  /// clearRollHint().
  void setRollHint(double rollDeg);
  void clearRollHint();
  /// Magnification relative to the designation (e.g. Z0 / Z from stereo range); the tracker uses
  /// it instead of its own scale estimate until clearScaleHint(). \throws vsr::InvalidArgument
  /// when not finite and positive.
  void setScaleHint(double scale);
  void clearScaleHint();

  /// While kLost/kSearching: the image point (full-resolution pixels, possibly outside the image)
  /// the control layer should bring to the image centre to look at the current point of the
  /// expanding search pattern. It moves with the motion hints. Otherwise the current position.
  [[nodiscard]] vpImagePoint getSearchTarget() const;
  /// Index of the current search-pattern point (0 = where the target was lost).
  [[nodiscard]] int getSearchStep() const;

  /// Corners (full-resolution pixels, clockwise on screen from the top left before roll) of the
  /// template footprint of \p level in the current view: the coarse template, or the foveal one
  /// (empty when that level is off, or before initTracking()).
  [[nodiscard]] std::vector<vsr::Point2d> getTemplateOutline(
      vsr::TrackLevel level = vsr::TrackLevel::kCoarse) const;

  /// Draws the template box and a cross on \p I through its attached vpDisplay (nothing happens
  /// when none is attached); does not flush.
  void display(const vpImage<unsigned char>& I, const vpColor& color = vpColor::green,
               unsigned int thickness = 1) const;
  /// Burns the template box and cross into the pixels of \p I (for overlay files, headless).
  void draw(vpImage<unsigned char>& I, unsigned char value = 255, unsigned int thickness = 1) const;
  void draw(vpImage<vpRGBa>& I, const vpColor& color = vpColor::green,
            unsigned int thickness = 1) const;

  /// Forgets the designation (state kIdle); keeps options and camera parameters.
  void reset();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  void updateVispMembers();
};
