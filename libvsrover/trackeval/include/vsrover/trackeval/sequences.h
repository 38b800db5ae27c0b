// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Image sequences with ground truth for evaluating trackers, built from real textures
/// (Debian packages: docs/references.md, section 4): a natural feature (a patch of one texture
/// with an irregular soft outline, like a rock) sits in surrounding terrain (another texture,
/// mirror-tiled), and a camera approaches it (scale growing), pans and tilts, rolls in jolts (a
/// wheel climbing a rock), with brightness changes, sensor noise and blur. Each frame is one affine
/// view of the world, so the position of the designated point is known exactly.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vsr::trackeval {

/// The textures, loaded once, from the folder holding skimage's gravel.png: \p dataDir (if
/// given: the skimage data folder itself, or a root the package was unpacked into), then the
/// standard data path (vsr::DataPath::standard(): $VSR_DEBIAN_DATA_DIR, the build's data cache,
/// the installed package).
class TextureLibrary {
 public:
  /// \throws vsr::IoError naming the file and the folders searched when a texture is missing,
  /// or the file when it cannot be read (vsrover/imageio/image_file.h).
  explicit TextureLibrary(const std::filesystem::path& dataDir = {});
  /// Texture by short name: "gravel", "grass", "moon", "brick".
  [[nodiscard]] const cv::Mat& get(const std::string& name) const;
  [[nodiscard]] static std::vector<std::string> names();
  /// Folder the textures were found in.
  [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path folder_;
  std::map<std::string, cv::Mat> textures_;
};

/// How one sequence moves and degrades.
struct SequenceSpec {
  std::string name;           ///< Unique, e.g. "roll_2_5/07".
  std::string set;            ///< Set it belongs to (see standardSets()).
  std::string background;     ///< Texture of the terrain.
  std::string feature;        ///< Texture of the feature.
  int frames = 60;            ///< Number of frames including the designation frame.
  std::uint64_t seed = 1;     ///< Everything random in the sequence derives from it.
  double scaleStart = 1.0;    ///< Image pixels per world (texture) pixel at the first frame ...
  double scaleEnd = 1.0;      ///< ... and at the last (exponential in between: a steady approach).
  double panSpeed = 4.0;      ///< Largest image speed of the pan/tilt motion, pixels per frame.
  double rollMinDeg = 0.0;    ///< Roll jolt amplitudes are drawn from [min, max] with a random sign
  double rollMaxDeg = 0.0;    ///< (max 0: no jolts).
  int rollJolts = 2;          ///< Number of jolts.
  bool photometric = false;   ///< Brightness (gain and offset) drifts and steps.
  double gainRange = 0.4;     ///< Gain stays within 1 +- gainRange.
  double noiseSigma = 2.0;    ///< Sensor noise (grey levels).
  double blurMaxSigma = 0.0;  ///< Gaussian blur sigma varies in [0, blurMaxSigma] (0: none).
};

/// One rendered frame.
struct Frame {
  cv::Mat image;         ///< 640x480 CV_8UC1.
  cv::Point2d truth;     ///< Where the designated point is (pixel centres at integers).
  double scale = 1.0;    ///< Magnification relative to the first frame.
  double rollDeg = 0.0;  ///< Roll of the image content (counter-clockwise on screen positive).
};

/// A rendered sequence: frame 0 is the designation frame, truth[0] the designated point.
struct Sequence {
  SequenceSpec spec;
  std::vector<Frame> frames;
};

/// Renders \p spec (about 2-5 ms per frame).
Sequence render(const SequenceSpec& spec, const TextureLibrary& textures);

/// Names of the standard sets, in report order: pan_tilt, approach_4x, roll_2_5, roll_5_10,
/// photometric, combined.
std::vector<std::string> standardSetNames();
/// The sets that make up the goal ("roll jolts up to 5 deg and 4x scale"): roll_2_5, combined.
std::vector<std::string> goalSetNames();
/// \p perSet sequences of each standard set, \p frames frames each, seeds derived from \p seed.
/// Background/feature texture pairs cycle through the library's combinations.
std::vector<SequenceSpec> standardSets(int perSet, int frames, std::uint64_t seed);

}  // namespace vsr::trackeval
