#include "mien/image/image.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <new>

#include "mien/base/atomic_file.hpp"
#include "mien/base/error.hpp"

namespace mien {
namespace {

PixelType pixel_type_of(const OIIO::TypeDesc& type) {
  if (type == OIIO::TypeDesc::HALF) return PixelType::half;
  if (type == OIIO::TypeDesc::UINT8) return PixelType::uint8;
  if (type == OIIO::TypeDesc::UINT16) return PixelType::uint16;
  return PixelType::float32;
}

OIIO::TypeDesc type_desc_of(PixelType type) {
  switch (type) {
    case PixelType::half:
      return OIIO::TypeDesc::HALF;
    case PixelType::uint8:
      return OIIO::TypeDesc::UINT8;
    case PixelType::uint16:
      return OIIO::TypeDesc::UINT16;
    case PixelType::float32:
      break;
  }
  return OIIO::TypeDesc::FLOAT;
}

ImageHeader header_of(const OIIO::ImageInput& input) {
  const OIIO::ImageSpec& spec = input.spec();
  ImageHeader header;
  header.data_window = {spec.x, spec.y, spec.width, spec.height};
  header.display_window = {spec.full_x, spec.full_y, spec.full_width, spec.full_height};
  header.channels = spec.channelnames;
  header.pixel_aspect = spec.get_float_attribute("PixelAspectRatio", 1.0f);
  // OpenEXR's standard attribute is framesPerSecond; newer OIIO names it FramesPerSecond, 2.4
  // passes the file's name through. The search ignores case, so it finds either.
  if (const OIIO::ParamValue* rate = spec.find_attribute("FramesPerSecond", OIIO::TypeRational)) {
    const int* ratio = static_cast<const int*>(rate->data());
    header.frames_per_second = FrameRateRatio{ratio[0], ratio[1]};
  }
  header.pixel_type = pixel_type_of(spec.format);
  header.format = input.format_name();
  for (const OIIO::ParamValue& attribute : spec.extra_attribs)
    if (attribute.type() == OIIO::TypeDesc::STRING &&
        attribute.name().string().rfind("mien:", 0) == 0)
      header.attributes[attribute.name().string()] = attribute.get_string();
  return header;
}

std::unique_ptr<OIIO::ImageInput> open_image(const std::string& path) {
  auto input = OIIO::ImageInput::open(path);
  if (!input) throw Error({path, {}, {}}, "cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw Error({path, {}, {}}, "image has no pixels");
  return input;
}

}  // namespace

const char* pixel_type_name(PixelType type) {
  switch (type) {
    case PixelType::half:
      return "half";
    case PixelType::uint8:
      return "uint8";
    case PixelType::uint16:
      return "uint16";
    case PixelType::float32:
      break;
  }
  return "float";
}

ImageHeader read_image_header(const std::string& path) { return header_of(*open_image(path)); }

Image read_image(const std::string& path) {
  const ErrorContext where{path, {}, {}};
  auto input = open_image(path);
  const OIIO::ImageSpec& spec = input->spec();
  const ImageHeader header = header_of(*input);
  Image image;
  image.data_window = header.data_window;
  image.display_window = header.display_window;
  image.channels = header.channels;
  image.pixel_aspect = header.pixel_aspect;
  image.frames_per_second = header.frames_per_second;
  image.file_pixel_type = header.pixel_type;

  image.attributes = header.attributes;

  // The data window is the header's word, and a damaged or hostile header can announce
  // anything: 2e9 × 2e9 ended in std::bad_alloc, naming no file. Bounded before allocating
  // (docs/reliability.md, "Input sizes"), and a refusal by the allocator within the bound
  // names the file too.
  const uint64_t values = static_cast<uint64_t>(spec.width) * static_cast<uint64_t>(spec.height) *
                          static_cast<uint64_t>(spec.nchannels);
  const std::string window = std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                             " x " + std::to_string(spec.nchannels) + " channels";
  if (values > kMaxImageValues)
    throw Error(where, "the data window, " + window + ", is larger than the " +
                           std::to_string(kMaxImageValues) +
                           " values (4 GiB as float) mien reads; the header is damaged or the "
                           "image is not a frame");
  try {
    image.pixels.resize(image.value_count());
  } catch (const std::bad_alloc&) {
    throw Error(where, "not enough memory for the data window, " + window + " (" +
                           std::to_string(values * sizeof(float) >> 20) + " MiB as float)");
  }
  if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
    throw Error(where, "cannot read pixels (truncated or corrupt file?): " + input->geterror());
  input->close();
  return image;
}

void write_image(const std::string& path, const Image& image) {
  const ErrorContext where{path, {}, {}};
  if (image.pixels.size() != image.value_count())
    throw Error(where, "pixel buffer holds " + std::to_string(image.pixels.size()) +
                           " values, the data window and channels need " +
                           std::to_string(image.value_count()));

  // Encoded in memory, then written by write_file_atomic, which checks every write and the
  // close: OIIO's PNG writer ignores a full disk and reports success over a truncated file.
  // The writer is chosen by the extension of the name given. The path is checked first, so
  // that a refused output (a directory, /dev/null) fails before the encoding.
  resolve_output_path(path);
  auto output = OIIO::ImageOutput::create(path);
  if (!output) throw Error(where, "no image writer for this file name: " + OIIO::geterror());

  OIIO::ImageSpec spec(image.data_window.width, image.data_window.height, image.channel_count(),
                       type_desc_of(image.file_pixel_type));
  spec.x = image.data_window.x;
  spec.y = image.data_window.y;
  spec.full_x = image.display_window.x;
  spec.full_y = image.display_window.y;
  spec.full_width = image.display_window.width;
  spec.full_height = image.display_window.height;
  spec.channelnames = image.channels;
  spec.attribute("PixelAspectRatio", image.pixel_aspect);
  if (image.frames_per_second) {
    const int ratio[2] = {image.frames_per_second->numerator, image.frames_per_second->denominator};
    spec.attribute("framesPerSecond", OIIO::TypeRational, ratio);  // OpenEXR's own name
  }
  spec.attribute("compression", "zip");
  for (const auto& [name, value] : image.attributes) spec.attribute(name, value);

  if (output->supports("ioproxy")) {
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput memory(encoded);
    if (!output->set_ioproxy(&memory) || !output->open(path, spec))
      throw Error(where, "cannot open for writing: " + output->geterror());
    if (!output->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()) || !output->close())
      throw Error(where, "cannot encode the image: " + output->geterror());
    write_file_atomic(path, encoded.data(), encoded.size());
    return;
  }
  // Writers that cannot encode to memory (DPX) write the temporary file themselves; the
  // file is read back whole before it replaces the target, since they too may not report
  // a failed write.
  AtomicFile file(path);
  if (!output->open(file.temporary_path(), spec))
    throw Error(where, "cannot open for writing: " + output->geterror());
  if (!output->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()) || !output->close())
    throw Error(where, "write failed: " + output->geterror());
  try {
    if (read_image(file.temporary_path()).pixels.size() != image.pixels.size())
      throw Error(where, "holds another number of pixels than were written");
  } catch (const Error& error) {
    throw Error(where, "write failed: the file written does not read back: " + error.message());
  }
  file.commit();
}

}  // namespace mien
