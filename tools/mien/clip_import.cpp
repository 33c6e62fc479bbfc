#include "clip_import.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "mien/base/error.hpp"
#include "mien/image/image.hpp"

extern char** environ;

namespace mien {
namespace {

// A program from PATH with its standard output on a pipe and its standard error in a
// scratch file (read when it has ended: ffmpeg -v error writes little, and a pipe that
// nobody drains could stall it).
class Program {
 public:
  Program(const std::vector<std::string>& argv, const std::string& clip) : name_(argv[0]) {
    char error_template[] = "/tmp/mien-ffmpeg-XXXXXX";
    error_fd_ = mkstemp(error_template);
    if (error_fd_ < 0)
      throw Error({clip, {}, {}}, "cannot make a scratch file for ffmpeg's errors");
    unlink(error_template);  // the open descriptor keeps it until we close it
    int out[2];
    if (pipe(out) != 0) throw Error({clip, {}, {}}, "cannot make a pipe for " + name_);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, error_fd_, STDERR_FILENO);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    std::vector<char*> args;
    for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
    args.push_back(nullptr);
    const int status = posix_spawnp(&pid_, name_.c_str(), &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(out[1]);
    out_fd_ = out[0];
    if (status != 0) {
      close(out_fd_);
      close(error_fd_);
      throw Error({clip, {}, {}},
                  status == ENOENT
                      ? name_ +
                            " is not on PATH (Mien decodes clips with ffmpeg and ffprobe: "
                            "install ffmpeg, e.g. apt-get install ffmpeg)"
                      : "cannot run " + name_ + ": " + std::strerror(status));
    }
  }
  ~Program() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      finish();
    }
    if (out_fd_ >= 0) close(out_fd_);
    if (error_fd_ >= 0) close(error_fd_);
  }
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  // Reads exactly `size` bytes; false at the end of the output before any byte.
  bool read_exactly(char* data, size_t size, size_t* got) {
    *got = 0;
    while (*got < size) {
      const ssize_t n = read(out_fd_, data + *got, size - *got);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      *got += static_cast<size_t>(n);
    }
    return true;
  }
  std::string read_all() {
    std::string text;
    char buffer[65536];
    for (;;) {
      const ssize_t n = read(out_fd_, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return text;
      text.append(buffer, static_cast<size_t>(n));
    }
  }
  // Waits for the program; its exit status (-1 when killed by a signal).
  int finish() {
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  // What it wrote to standard error (ffmpeg's message).
  std::string errors() const {
    std::string text;
    char buffer[4096];
    ssize_t n;
    lseek(error_fd_, 0, SEEK_SET);
    while ((n = read(error_fd_, buffer, sizeof buffer)) > 0 && text.size() < 16384)
      text.append(buffer, static_cast<size_t>(n));
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    return text.empty() ? "(no message)" : text;
  }

 private:
  std::string name_;
  pid_t pid_ = -1;
  int out_fd_ = -1;
  int error_fd_ = -1;
};

double ratio(const std::string& text, char separator, double otherwise) {
  const size_t at = text.find(separator);
  if (at == std::string::npos) return otherwise;
  try {
    const double n = std::stod(text.substr(0, at)), d = std::stod(text.substr(at + 1));
    return n > 0 && d > 0 ? n / d : otherwise;
  } catch (const std::exception&) {
    return otherwise;
  }
}

// "30000/1001" as whole numbers, or nothing when ffprobe has no rate ("0/0") or more than
// an int holds.
std::optional<FrameRateRatio> whole_ratio(const std::string& text) {
  const size_t at = text.find('/');
  if (at == std::string::npos) return std::nullopt;
  try {
    size_t used_n = 0, used_d = 0;
    const long long n = std::stoll(text.substr(0, at), &used_n),
                    d = std::stoll(text.substr(at + 1), &used_d);
    if (used_n != at || used_d != text.size() - at - 1 || n <= 0 || d <= 0 || n > INT_MAX ||
        d > INT_MAX)
      return std::nullopt;
    return FrameRateRatio{static_cast<int>(n), static_cast<int>(d)};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string text_field(const nlohmann::json& stream, const char* name) {
  const auto it = stream.find(name);
  return it != stream.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

ClipInfo probe_clip(const std::string& clip) {
  Program probe(
      {"ffprobe", "-v", "error", "-select_streams", "v:0", "-count_packets", "-show_entries",
       "stream=codec_name,width,height,sample_aspect_ratio,avg_frame_rate,color_space,"
       "color_range,pix_fmt,bits_per_raw_sample,nb_read_packets",
       "-of", "json", "file:" + clip},
      clip);
  const std::string output = probe.read_all();
  if (probe.finish() != 0)
    throw Error({clip, {}, {}}, "ffprobe cannot read this clip: " + probe.errors());
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(output);
  } catch (const std::exception& error) {
    throw Error({clip, {}, {}}, std::string("ffprobe's answer is not JSON: ") + error.what());
  }
  if (!doc.contains("streams") || !doc["streams"].is_array() || doc["streams"].empty())
    throw Error({clip, {}, {}}, "holds no video stream");
  const nlohmann::json& stream = doc["streams"][0];
  ClipInfo info;
  info.width = stream.value("width", 0);
  info.height = stream.value("height", 0);
  info.codec = text_field(stream, "codec_name");
  try {
    info.frame_count = std::stoi(text_field(stream, "nb_read_packets"));
  } catch (const std::exception&) {
    info.frame_count = 0;
  }
  if (info.width <= 0 || info.height <= 0 || info.frame_count <= 0)
    throw Error({clip, {}, {}}, "its video stream has no pictures ffprobe can count");
  info.frame_rate = ratio(text_field(stream, "avg_frame_rate"), '/', 0);
  info.frames_per_second = whole_ratio(text_field(stream, "avg_frame_rate"));
  info.pixel_aspect = ratio(text_field(stream, "sample_aspect_ratio"), ':', 1);

  const std::string space = text_field(stream, "color_space"),
                    range = text_field(stream, "color_range"),
                    pix_fmt = text_field(stream, "pix_fmt");
  if (space == "bt709") {
    info.matrix = "bt709", info.matrix_tagged = true;
  } else if (space == "smpte170m" || space == "bt470bg" || space == "fcc") {
    info.matrix = "bt601", info.matrix_tagged = true;
  } else if (space == "bt2020nc" || space == "bt2020c") {
    info.matrix = "bt2020", info.matrix_tagged = true;
  } else {
    info.matrix = info.height >= 720 ? "bt709" : "bt601";
  }
  // yuvj* formats are JPEG's full range whatever the tag says.
  if (range == "pc" || pix_fmt.rfind("yuvj", 0) == 0) {
    info.range = "pc", info.range_tagged = true;
  } else {
    info.range = "tv", info.range_tagged = range == "tv";
  }
  const std::string bits = text_field(stream, "bits_per_raw_sample");
  const bool deep = (!bits.empty() && bits != "8") || pix_fmt.find("p10") != std::string::npos ||
                    pix_fmt.find("p12") != std::string::npos ||
                    pix_fmt.find("p16") != std::string::npos;
  info.bits = deep ? 16 : 8;
  return info;
}

void convert_clip(const std::string& clip, const ClipInfo& info, const FrameSequence& out,
                  int first, int last, const Progress& progress) {
  if (first < 1 || last < first || last > info.frame_count)
    throw Error({clip, {}, "frames"}, "frames " + std::to_string(first) + "-" +
                                          std::to_string(last) + " asked for; the clip has " +
                                          std::to_string(info.frame_count) + " (1-" +
                                          std::to_string(info.frame_count) + ")");
  const std::string format = info.bits == 16 ? "rgb48le" : "rgb24";
  // "file:" keeps a clip named like an option or a URL a file.
  Program ffmpeg({"ffmpeg", "-v", "error", "-nostdin", "-i", "file:" + clip, "-frames:v",
                  std::to_string(last), "-vf",
                  "scale=in_color_matrix=" + info.matrix + ":in_range=" + info.range +
                      ":out_range=pc,format=" + format,
                  "-fps_mode", "passthrough", "-f", "rawvideo", "-"},
                 clip);
  const OIIO::TypeDesc sample = info.bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  const OIIO::ImageSpec rgb_spec(info.width, info.height, 3, sample);
  std::vector<char> bytes(rgb_spec.image_bytes());
  const int total = last - first + 1;
  for (int frame = 1; frame <= last; ++frame) {
    size_t got = 0;
    if (!ffmpeg.read_exactly(bytes.data(), bytes.size(), &got)) {
      const int status = ffmpeg.finish();
      throw Error({clip, frame, {}}, "ffmpeg " + std::string(status == 0 ? "ended" : "failed") +
                                         " after " + std::to_string(frame - 1) + " pictures" +
                                         (got > 0 ? " (the next one cut short)" : "") + ": " +
                                         ffmpeg.errors());
    }
    if (frame < first) continue;
    // OpenImageIO's own sRGB -> linear (what oiiotool --colorconvert sRGB linear runs).
    const OIIO::ImageBuf rgb(rgb_spec, bytes.data());
    OIIO::ImageBuf linear(OIIO::ImageSpec(info.width, info.height, 3, OIIO::TypeDesc::FLOAT));
    if (!OIIO::ImageBufAlgo::colorconvert(linear, rgb, "sRGB", "linear"))
      throw Error({clip, frame, {}}, "sRGB -> linear conversion failed: " + linear.geterror());
    Image image;
    image.data_window = image.display_window = {0, 0, info.width, info.height};
    image.channels = {"R", "G", "B", "A"};
    image.file_pixel_type = PixelType::half;
    image.pixel_aspect = static_cast<float>(info.pixel_aspect);
    image.frames_per_second = info.frames_per_second;  // the stream's rate, for track and retime
    image.pixels.assign(image.value_count(), 1.0f);  // alpha 1: opaque
    std::vector<float> values(static_cast<size_t>(info.width) * info.height * 3);
    linear.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, values.data());
    for (size_t p = 0; p < values.size() / 3; ++p)
      for (int c = 0; c < 3; ++c) image.pixels[p * 4 + c] = values[p * 3 + c];
    write_image(out.path(frame), image);
    if (progress && !progress({frame - first + 1, total, {}})) return;
  }
  ffmpeg.finish();  // it stops by itself after `last` pictures
}

}  // namespace mien
