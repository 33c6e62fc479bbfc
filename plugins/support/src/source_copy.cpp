#include "mien/ofx/source_copy.hpp"

#include <cmath>

#include "mien/base/error.hpp"
#include "mien/ofx/core_view.hpp"
#include "mien/pixels/boundary_blend.hpp"

namespace mien::ofx {

SourceCopy copy_source_to_output(const Clip& source, const Clip& output, const RenderArguments& args,
                                 double source_time) {
  SourceCopy copy;
  copy.output = output.fetch(args.time);
  copy.source = source.fetch(source_time);
  if (!copy.output) throw mien::Error({}, "the host gave no output image");
  if (!copy.source)
    throw mien::Error({{}, static_cast<int>(std::lround(source_time)), source.name()}, "no Source image");
  copy.frame = host_frame(source, copy.source, source_time, args.render_scale);
  const int frame_height = copy.frame.height;
  copy.view = to_core_view(copy.output.view(), frame_height);
  copy.roi = mien::intersect(to_core_rect(args.window, frame_height), copy.view.bounds);
  mien::copy_pixels(to_core_view(copy.source.view(), frame_height), copy.view, copy.roi);
  return copy;
}

}  // namespace mien::ofx
