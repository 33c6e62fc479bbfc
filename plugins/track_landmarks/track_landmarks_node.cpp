// org.mien.TrackLandmarks: 68-point landmarks through the clip (dlib), the node form of
// `mien track`. The "Track" button analyses the Source clip's whole frame range (progress,
// cancel) and writes the landmark sidecar atomically; rendering reads only the sidecar and
// draws the landmarks over Source, so renders are cheap and every frame is the same on any
// machine that has the sidecar.
#include "nodes.hpp"

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "mien/base/error.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/ofx/analyse.hpp"
#include "mien/ofx/clip.hpp"
#include "mien/ofx/core_view.hpp"
#include "mien/ofx/effect.hpp"
#include "mien/ofx/messages.hpp"
#include "mien/ofx/output_file.hpp"
#include "mien/ofx/params.hpp"
#include "mien/ofx/sidecar_cache.hpp"
#include "mien/ofx/sidecar_frames.hpp"
#include "mien/ofx/source_copy.hpp"
#include "mien/review/overlay.hpp"
#include "mien/sidecar/landmark_track.hpp"
#include "mien/stage/track_stage.hpp"
#include "mien/track/landmark_tracker.hpp"

namespace {

using namespace mien::ofx;

// The parameters' names, as hosts, graphs and project files know them: each spelled once.
namespace param {
constexpr const char* landmarks_file = "landmarks_file";
constexpr const char* predictor_file = "predictor_file";
constexpr const char* source_encoding = "source_encoding";
constexpr const char* show_overlay = "show_overlay";
constexpr const char* whole_clip = "whole_clip";
constexpr const char* first_frame = "first_frame";
constexpr const char* last_frame = "last_frame";
constexpr const char* revision = "revision";
}  // namespace param

constexpr const char* kIdentifier = "org.mien.TrackLandmarks";
constexpr const char* kTrackButton = "track";
constexpr const char* kDescription =
    "Track Landmarks: the 68 iBUG facial landmarks of one face through the clip, with dlib's "
    "HOG face detector and shape predictor (Kazemi & Sullivan 2014). Press Track to analyse the "
    "Source clip's frames (all, or the range set: one shot of a longer clip); the landmarks go "
    "to the landmark file (JSON, written atomically), which Fit Face reads. The output is Source with the landmarks drawn: green "
    "where the face was detected, yellow where it was followed from the frame before, a red "
    "border where it was lost. Float Source images are taken as linear light (as OFX float "
    "images are); choose 'display-encoded' when the host hands the node sRGB-like values.";

class TrackLandmarks : public Effect {
 public:
  explicit TrackLandmarks(OfxImageEffectHandle handle)
      : Effect(handle),
        source_(handle, kOfxImageEffectSimpleSourceClipName),
        output_(handle, kOfxImageEffectOutputClipName),
        landmarks_file_(handle, param::landmarks_file),
        predictor_file_(handle, param::predictor_file),
        source_encoding_(handle, param::source_encoding),
        show_overlay_(handle, param::show_overlay),
        whole_clip_(handle, param::whole_clip),
        first_frame_(handle, param::first_frame),
        last_frame_(handle, param::last_frame),
        revision_(handle, param::revision),
        frame_offset_(handle) {}

  void changed_param(const std::string& name, const std::string& reason, double time) override {
    if (!pressed(name, reason, kTrackButton)) return;
    const std::string path = landmarks_file_.value(time);
    if (path.empty()) throw mien::Error({{}, {}, param::landmarks_file}, "choose the landmark file to write first");
    mien::TrackerOptions options;
    if (const std::string predictor = predictor_file_.value(time); !predictor.empty())
      options.predictor_path = predictor;
    // Before minutes of tracking: a plate frame or another node's file is never replaced.
    check_output_param({{param::predictor_file, options.predictor_path}},
                       {param::landmarks_file, path}, mien::kLandmarkTrackSchema);
    const bool display_encoded = source_encoding_.value(time) == 1;
    mien::TrackStage stage(
        options, "Track Landmarks node (dlib shape predictor " + options.predictor_path + ")");
    const AnalyseResult result = analyse_clip(
        handle(), source_, "Tracking landmarks",
        [&](double t, const Image& image) {
          const int number =
              frame_offset_.sidecar_frame(t);  // the track numbers frames as the files
          if (image.view().render_scale.x != 1.0 || image.view().render_scale.y != 1.0)
            throw mien::Error({{}, number, kOfxImageEffectSimpleSourceClipName},
                              "the host gave a reduced (proxy) image: track at full resolution");
          const OfxRectD rod = source_.region_of_definition(t);
          const int width =
              static_cast<int>(std::lround((rod.x2 - rod.x1) / image.view().pixel_aspect));
          const int height = static_cast<int>(std::lround(rod.y2 - rod.y1));
          mien::Image frame = to_core_image(image.view(), width, height);
          frame.pixel_aspect =
              static_cast<float>(image.view().pixel_aspect);  // the tracker squares it
          if (display_encoded)
            frame.file_pixel_type = mien::PixelType::uint8;  // encoding_of(): display-referred
          // One shot: every frame the first's size and pixel aspect.
          stage.add(frame, number, {}, kOfxImageEffectSimpleSourceClipName);
        },
        range_at(time));
    if (result.cancelled) {
      post_message(handle(), kOfxMessageMessage, "Tracking cancelled: the landmark file was not changed.");
      return;
    }
    mien::LandmarkTrack track = std::move(stage).take();
    if (track.frames.empty())
      throw mien::Error({{}, {}, kOfxImageEffectSimpleSourceClipName},
                        "the host gave no Source frame to track");
    // As `mien track`: no face anywhere is an error, and the file on disk stays as it was.
    mien::require_a_face(track, {path, {}, {}}, "the landmark file was not changed");
    const mien::TrackSummary summary = mien::summarize_track(track);
    // The host's rate of the Source clip, as `mien track` states the frames' framesPerSecond:
    // Fit Face carries it to Retime DTW, whose limits are in seconds. 0: the host does not say.
    if (const double rate = source_.frame_rate(); mien::is_valid_frame_rate(rate)) track.frame_rate = rate;
    mien::write_landmark_track(path, track);
    revision_.set_value(revision_.value(time) + 1);  // the output changed: hosts re-render
    // The warnings `mien track` gives, in one message (a host may show each as a dialog).
    std::string warning;
    if (!summary.lost.empty())
      warning = "Tracked " + std::to_string(track.frames.size()) +
                " frames; the face was lost in " + std::to_string(summary.lost.size()) +
                " of them (" + mien::format_frame_range(summary.lost) +
                ", red border): Fit Face fills those in. ";
    if (summary.median_face_width_px < mien::kSmallestTrackedFaceWidth)
      warning += "The face is " + std::to_string(std::lround(summary.median_face_width_px)) +
                 " px wide; the detector and predictor work on faces from " +
                 std::to_string(std::lround(mien::kSmallestTrackedFaceWidth)) +
                 " px, so its points are coarse.";
    if (!warning.empty()) post_message(handle(), kOfxMessageWarning, warning);
  }

  void render(const RenderArguments& args) override {
    const SourceCopy copy = copy_source_to_output(source_, output_, args, args.time);
    const mien::ImageView& out = copy.view;
    const mien::Rect& roi = copy.roi;
    if (!show_overlay_.value(args.time)) return;
    const std::string path = landmarks_file_.value(args.time);
    if (path.empty() || !std::filesystem::exists(path)) {
      set_persistent_message(handle(), kOfxMessageWarning, "Not tracked yet: choose a landmark file and press Track.");
      return;
    }
    const auto track = tracks_.get(path);
    const int number = frame_offset_.sidecar_frame(args.time);
    const mien::LandmarkFrame* frame = track->find(number);
    if (!frame) {  // outside the tracked range: Source as it is
      if (!track->frames.empty())
        warn_frame_not_in_sidecar(handle(), source_, args.time, number, track->frames.front().frame,
                                  track->frames.back().frame, "the landmark file " + path);
      return;
    }
    // The track's full-resolution coordinates on the host's frame, at its render scale.
    const double to_frame =
        sidecar_to_frame_scale(copy.frame, track->image_width, track->image_height, path);
    mien::OverlayTransform transform;
    transform.scale_x = copy.frame.render_scale.x * to_frame;
    transform.scale_y = copy.frame.render_scale.y * to_frame;
    mien::draw_landmark_overlay(out, roi, *frame, track->point_count, transform);
  }

 private:
  // The frames to track: the clip's, or the range the user set (one shot of a longer clip).
  std::optional<OfxRangeD> range_at(double time) const {
    if (whole_clip_.value(time)) return std::nullopt;
    const int first = first_frame_.value(time), last = last_frame_.value(time);
    if (last < first) throw mien::Error({{}, {}, param::last_frame}, "the last frame to track comes before the first");
    return OfxRangeD{static_cast<double>(first), static_cast<double>(last)};
  }

  Clip source_, output_;
  StringParam landmarks_file_, predictor_file_;
  ChoiceParam source_encoding_;
  BoolParam show_overlay_, whole_clip_;
  IntParam first_frame_, last_frame_, revision_;
  FrameOffsetParam frame_offset_;
  SidecarCache<mien::LandmarkTrack> tracks_{[](const std::string& path) { return mien::read_landmark_track(path); }};
};

void describe_in_context(OfxImageEffectHandle descriptor, const std::string&) {
  define_clip(descriptor, kOfxImageEffectSimpleSourceClipName);
  define_clip(descriptor, kOfxImageEffectOutputClipName);
  const ParamDefiner params(descriptor);
  params.define_string(param::landmarks_file, "Landmark file", "", kOfxParamStringIsFilePath,
                       "where Track writes the landmarks (JSON, docs/formats.md); Fit Face reads it")
      .set_int(kOfxParamPropStringFilePathExists, 0);  // a file to write
  params.define_string(param::predictor_file, "Predictor", mien::TrackerOptions{}.predictor_path, kOfxParamStringIsFilePath,
                       "a dlib 68-point shape predictor (default: Debian's libdlib-data)");
  params.define_choice(param::source_encoding, "Source values", {"linear", "display-encoded"}, 0,
                       "how the host's float values encode light: linear (OFX's convention) or sRGB-like");
  params.define_bool(param::show_overlay, "Show landmarks", true, "draw the landmarks over Source");
  params.define_bool(param::whole_clip, "Whole clip", true, "track every frame of the clip; off: the frames below");
  constexpr int kFrameLimit = 2'000'000'000;
  params.define_int(param::first_frame, "First frame", 1, -kFrameLimit, kFrameLimit, "the first frame to track");
  params.define_int(param::last_frame, "Last frame", 1, -kFrameLimit, kFrameLimit, "the last frame to track");
  define_frame_offset_param(params);
  define_analyse_button(params, kTrackButton, "Track", "track the clip (or the frames set) and write the landmark file");
  // Bumped by every Track: the output depends on the landmark file, which hosts do not see.
  params.define_int(param::revision, "Revision", 0, 0, 1 << 30, "how many times Track has run")
      .set_int(kOfxParamPropEnabled, 0);
}

}  // namespace

PluginDefinition mien::ofx::track_landmarks_definition() {
  PluginDefinition p;
  p.identifier = kIdentifier;
  p.label = "Track Landmarks";
  p.description = kDescription;
  p.contexts = {kOfxImageEffectContextFilter, kOfxImageEffectContextGeneral};
  p.thread_safety = kOfxImageEffectRenderFullySafe;  // renders read the locked sidecar cache
  p.supports_tiles = true;
  p.multi_resolution = true;
  p.describe_in_context = describe_in_context;
  p.create = [](OfxImageEffectHandle handle) { return std::make_unique<TrackLandmarks>(handle); };
  return p;
}
