// The built-in read and write nodes: frames of an EXR (or any OIIO-readable) sequence to
// and from host images. Files are y down from the display window's top-left corner; OFX
// images are y up from its bottom-left corner, so reading shows the file's rows through a
// negative row stride and writing turns them back.
#pragma once

#include <memory>
#include <string>

#include "host_image.hpp"
#include "mien/image/image.hpp"
#include "render_node.hpp"

namespace mien::render {

// The frame at scale 1, RGBA (missing colour channels 0, missing alpha 1).
std::shared_ptr<HostImage> read_frame(const std::string& path, const std::string& unique_id);

// Region of definition, in canonical coordinates, of a file with this header.
OfxRectD canonical_region(const ImageHeader& header);

// Pixel bounds at `scale` of a canonical region (x divided by the pixel aspect).
OfxRectI pixel_bounds(const OfxRectD& rod, double scale, double pixel_aspect);

// The file image for `image`, rendered at 1 / `factor` of the project's size.
Image file_image(const HostImage& image, const ProjectFormat& project, int factor,
                 PixelType pixel_type);

}  // namespace mien::render
