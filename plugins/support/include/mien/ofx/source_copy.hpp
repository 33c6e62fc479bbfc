// The render preamble of nodes whose output is a Source frame (with or without something
// drawn over it): fetch both images, copy the Source pixels of the render window into the
// output, and hand back the output as core's view for drawing.
#pragma once

#include "mien/image/image_view.hpp"
#include "mien/ofx/clip.hpp"
#include "mien/ofx/effect.hpp"
#include "mien/ofx/host_frame.hpp"

namespace mien::ofx {

struct SourceCopy {
  Image output, source;  // held so that the views stay valid
  mien::ImageView view;  // the output, core's coordinates (y down)
  mien::Rect roi;        // the render window within it
  HostFrame frame;       // the frame the host renders (host_frame.hpp)
};

// Source at `source_time` (the render time unless a retime says otherwise). Throws
// mien::Error naming the clip and frame when the host gives no image.
SourceCopy copy_source_to_output(const Clip& source, const Clip& output, const RenderArguments& args,
                                 double source_time);

}  // namespace mien::ofx
