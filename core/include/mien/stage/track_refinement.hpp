// The refinement stage: a track re-weighted and partly re-predicted with the joint fit of it
// (the mathematics is mien/track/fit_guided_track.hpp; this checks and records provenance).
#pragma once

#include <string>

#include "mien/image/frame_sequence.hpp"
#include "mien/model/face_model.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/landmark_track.hpp"
#include "mien/track/fit_guided_track.hpp"
#include "mien/track/landmark_tracker.hpp"

namespace mien {

// The whole refinement of the track at `track_path` (what `mien track --refine-with` runs):
// checks the fit is of that track and of `model`, re-weights every point by c_fit, predicts
// flagged frames again from `sequence`'s frames, and records the refinement in the track
// (TrackRefinement). Frames unreadable: mien::Error naming file and frame.
LandmarkTrack refine_track_with_fit(const FrameSequence& sequence, const std::string& track_path,
                                    const FitSidecar& fit, const std::string& fit_path,
                                    const FaceModel& model, const TrackerOptions& options,
                                    RefineReport* report = nullptr);

}  // namespace mien
