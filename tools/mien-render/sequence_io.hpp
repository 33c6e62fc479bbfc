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
// `header`, when given, receives the file's windows, channels and pixel aspect.
std::shared_ptr<HostImage> read_frame(const std::string& path, const std::string& unique_id,
                                      ImageHeader* header = nullptr);

// Region of definition, in canonical coordinates, of a file with this header.
OfxRectD canonical_region(const ImageHeader& header);

// Pixel bounds at `scale` of a canonical region (x divided by the pixel aspect).
OfxRectI pixel_bounds(const OfxRectD& rod, double scale, double pixel_aspect);

// The file image for `image`, rendered at 1 / `factor` of the project's size: R, G, B, and A
// unless `alpha` is false (an opaque image of RGB-only plates is written RGB, as read).
Image file_image(const HostImage& image, const ProjectFormat& project, int factor,
                 PixelType pixel_type, bool alpha = true);

// Whether a channel is one an OFX image does not carry (Z, diffuse.R...): not R, G, B or A.
bool is_other_channel(const std::string& name);

// Appends `plate`'s channels other than R, G, B and A to `out`, at the same pixels (0 where
// `plate`'s data window does not reach), in `plate`'s order: the layers an OFX graph cannot
// carry (Z, diffuse.R...) pass around it, as compositing hosts pass them. Both images are of
// one display window, at full scale.
void add_other_channels(Image& out, const Image& plate);

}  // namespace mien::render
