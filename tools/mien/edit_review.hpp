// Which frames `mien edit`'s previews show, so that they show the edit: the section the
// edit changes (not the whole shot), its peak, and the stretch where the source position
// moves fastest — where a retimed edit would pop if it did.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mien/image/frame_sequence.hpp"
#include "mien/image/image.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/retime_sidecar.hpp"

namespace mien::cli {

struct EditReview {
  std::vector<int> section;  // frames the edit changes (β' ≠ β, γ' ≠ γ or s(t) ≠ t); all when none
  int peak = 0;  // the frame whose target differs most from its own face (‖β' − β‖)
  std::vector<int> sheet;  // six frames across the section, the peak among them
  // Twelve consecutive frames around the largest step s(t) − s(t − 1); where the map never
  // steps faster than the shot plays, around the fastest change of the edit (β' − β).
  std::vector<int> fastest;
  std::vector<int> movie;  // the section with a second either side
};

// `frames`: the edited frames, ascending, all held by both sidecars.
EditReview review_edit(const FitSidecar& fit, const RetimeSidecar& retime,
                       const std::vector<int>& frames, double fps);
// The same from the sidecars' files, at the fit's frame rate (25 when it states none).
EditReview review_edit(const std::string& fit_path, const std::string& retime_path,
                       const std::vector<int>& frames);

// What the previews frame the face by: the face's box (flow matte > 0) of each frame whose
// flow `mien edit` rendered, in display-window pixels, and the frame's size; or (`mien
// preview`) the flow files to find them in.
struct FaceBoxes {
  std::map<int, Rect> of_frame;
  int width = 0, height = 0;
  std::optional<FrameSequence> flow;  // read for the frames the map does not hold
};

// The box of a flow image's matte (A > 0) in display-window pixels; empty without a face.
Rect matte_box(const Image& flow);

// `mien edit`'s previews of an edit into `folder`: contact_sheet.png (the section's sheet),
// fastest.png (the twelve frames, the face), before_after.mp4 (the section and a second either
// side; when ffmpeg is installed). Prints what it wrote.
void write_edit_previews(const FrameSequence& source, const FrameSequence& edited,
                         const FaceBoxes& faces, const std::string& fit_path,
                         const std::string& retime_path, const std::vector<int>& frames,
                         const std::string& folder);

// The face's box over `frames` (the union of their boxes; a frame without one, in the map or
// the flow files, adds nothing),
// grown by a tenth of its size on each side, in display-window pixels; empty when no frame
// has a face.
Rect face_box(const FaceBoxes& faces, const std::vector<int>& frames);

}  // namespace mien::cli
