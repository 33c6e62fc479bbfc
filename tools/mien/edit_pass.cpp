#include "edit_pass.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <mutex>
#include <set>

#include "blend_pass.hpp"
#include "frame_pool.hpp"
#include "mien/base/error.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/image_view.hpp"
#include "mien/image/output_check.hpp"
#include "mien/model/model_cache.hpp"
#include "mien/pixels/edit_frames.hpp"
#include "mien/pixels/flow_image.hpp"
#include "mien/stage/flow_stage.hpp"
#include "model_path.hpp"

namespace mien::cli {
namespace {

// What make_flow_image needs of frame t, from the frame itself: it is read whole anyway.
ImageHeader header_of(const Image& frame) {
  ImageHeader header;
  header.data_window = frame.data_window;
  header.display_window = frame.display_window;
  header.channels = frame.channels;
  header.pixel_aspect = frame.pixel_aspect;
  return header;
}

}  // namespace

FaceBoxes run_flow_and_blend_pass(const FlowJob& flow_job, const BlendJob& blend_job,
                                  bool keep_flow, const std::vector<int>& boxes_wanted) {
  const std::set<int> box_wanted(boxes_wanted.begin(), boxes_wanted.end());
  const FrameSequence source(flow_job.source), flow_out(flow_job.out), out(blend_job.out);
  const std::string model_path = resolve_model_path(flow_job.model);
  const auto shared_model = shared_face_model(model_path);  // read once per process
  const auto fit = std::make_shared<const FitSidecar>(read_fit_sidecar(flow_job.fit));
  const auto retime = std::make_shared<const RetimeSidecar>(read_retime_sidecar(flow_job.retime));
  const ExpressionFlowStage stage(shared_model, fit, flow_job.fit, retime, flow_job.retime);
  const EditFrames& edit = stage.frames();

  // The blend's checks (its flow files aside), then the flow's, before any frame is written.
  const BlendPass pass = prepare_blend_pass(blend_job, false);
  for (const int t : pass.frames) {
    if (!edit.has_frame(t))
      throw Error({flow_job.retime, t, {}}, "no such output frame in the retime sidecar");
    check_frame_matches_fit(read_image_header(source.path(t)), *fit, source.path(t), t);
  }
  if (keep_flow) {
    std::vector<std::string> inputs = sequence_paths(source, pass.frames),
                             outputs = sequence_paths(flow_out, pass.frames);
    for (const std::string& path : {flow_job.fit, flow_job.retime, model_path, blend_job.retime})
      inputs.push_back(path);
    for (const std::string& path : sequence_paths(out, pass.frames)) outputs.push_back(path);
    check_outputs(inputs, outputs);
  }

  BoundaryBlendStage blend_stage;  // plans are not kept: each frame is rendered once, whole
  BlendTally tally;
  std::mutex mutex;
  FaceBoxes boxes;
  double largest = 0;
  for_each_frame(pass.frames, blend_job.threads, "flow and blend", [&](int t) {
    const Image target = read_image(source.path(t));
    const bool alone = edit.leaves_alone(t);
    if (alone && !keep_flow && box_wanted.count(t) == 0) {
      write_image(out.path(t), target);  // the edit leaves this frame alone: I_t as it is
      tally.add(true, 0, t);
      return;
    }
    Image face_flow = make_flow_image(header_of(target));
    stage.render(t, flow_job.options, view_of(face_flow), window_in_image_coordinates(face_flow));
    if (keep_flow) {
      face_flow.attributes =
          flow_provenance(pass.retime_checksum, t, edit.source_position(t), alone);
      write_image(flow_out.path(t), face_flow);
    }
    {
      const Rect box = matte_box(face_flow);
      const double frame_largest = largest_face_displacement(face_flow);
      const std::lock_guard<std::mutex> lock(mutex);
      boxes.of_frame[t] = box;
      boxes.width = face_flow.display_window.width, boxes.height = face_flow.display_window.height;
      largest = std::max(largest, frame_largest);
    }
    if (alone) {
      write_image(out.path(t), target);
      tally.add(true, 0, t);
      return;
    }
    tally.add(false, blend_and_write_frame(blend_job, pass, blend_stage, t, target, face_flow), t);
  });
  if (keep_flow)
    std::printf("wrote %s: %zu flow frames\n", flow_out.pattern().c_str(), pass.frames.size());
  std::printf("flow: largest displacement %.1f px\n", largest);
  tally.print(out.pattern(), pass.frames.size());
  return boxes;
}

}  // namespace mien::cli
