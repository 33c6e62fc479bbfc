#include "mien/pixels/background_flow.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <cmath>

#include "mien/base/error.hpp"
#include "mien/pixels/display_code.hpp"

namespace mien {
namespace {

// The largest side DIS matches at (pixels); larger regions are reduced by a whole factor.
constexpr int kMaxFlowSide = 640;

// Luma of linear light as DIS's 8-bit intensity (display_code.hpp).
unsigned char display_luma(const float* pixel, int channels) {
  return display_code(channels >= 3 ? 0.2126f * pixel[0] + 0.7152f * pixel[1] + 0.0722f * pixel[2]
                                    : pixel[0]);
}

cv::Mat luma_of(const ConstImageView& image, const Rect& region) {
  cv::Mat luma(region.height, region.width, CV_8UC1);
  for (int y = 0; y < region.height; ++y) {
    const float* in = image.pixel(region.x, region.y + y);
    unsigned char* out = luma.ptr<unsigned char>(y);
    for (int x = 0; x < region.width; ++x, in += image.channels) out[x] = display_luma(in, image.channels);
  }
  return luma;
}

int opencv_preset(DisPreset preset) {
  switch (preset) {
    case DisPreset::ultrafast: return cv::DISOpticalFlow::PRESET_ULTRAFAST;
    case DisPreset::fast: return cv::DISOpticalFlow::PRESET_FAST;
    case DisPreset::medium: return cv::DISOpticalFlow::PRESET_MEDIUM;
  }
  return cv::DISOpticalFlow::PRESET_MEDIUM;
}

}  // namespace

const char* dis_preset_name(DisPreset preset) {
  switch (preset) {
    case DisPreset::ultrafast: return "ultrafast";
    case DisPreset::fast: return "fast";
    case DisPreset::medium: return "medium";
  }
  return "?";
}

DisPreset parse_dis_preset(const std::string& name) {
  for (const DisPreset preset : {DisPreset::ultrafast, DisPreset::fast, DisPreset::medium})
    if (name == dis_preset_name(preset)) return preset;
  throw Error({}, "unknown DIS preset '" + name + "' (ultrafast, fast or medium)");
}

FlowField background_flow(const ConstImageView& frame_t, const ConstImageView& frame_j,
                          const Rect& region, DisPreset preset) {
  if (!contains(frame_t.bounds, region) || !contains(frame_j.bounds, region))
    throw Error({}, "background flow: the region lies outside a frame's pixels");
  FlowField field;
  field.bounds = region;
  field.displacement.assign(static_cast<size_t>(std::max(0, region.width)) * std::max(0, region.height),
                            Eigen::Vector2f::Zero());
  // DIS needs a few patches of room; a sliver of a region has no flow to find.
  if (region.width < 16 || region.height < 16) return field;

  cv::Mat from = luma_of(frame_t, region), to = luma_of(frame_j, region);
  // A large region is matched at a reduced size: the background flow only has to line up
  // the surroundings of the face, which move smoothly, and DIS's cost grows with the pixels.
  const int reduction = (std::max(region.width, region.height) + kMaxFlowSide - 1) / kMaxFlowSide;
  if (reduction > 1) {
    const cv::Size reduced((region.width + reduction - 1) / reduction, (region.height + reduction - 1) / reduction);
    cv::resize(cv::Mat(from), from, reduced, 0, 0, cv::INTER_AREA);
    cv::resize(cv::Mat(to), to, reduced, 0, 0, cv::INTER_AREA);
  }
  cv::Mat flow;
  cv::Ptr<cv::DISOpticalFlow> dis = cv::DISOpticalFlow::create(opencv_preset(preset));
  dis->calc(from, to, flow);  // from(y, x) ~ to(y + flow.y, x + flow.x): a backward map
  if (reduction > 1) {
    const cv::Scalar to_full_pixels(static_cast<double>(region.width) / from.cols,
                                    static_cast<double>(region.height) / from.rows);
    cv::resize(cv::Mat(flow), flow, cv::Size(region.width, region.height), 0, 0, cv::INTER_LINEAR);
    cv::multiply(flow, to_full_pixels, flow);
  }
  for (int y = 0; y < region.height; ++y) {
    const cv::Vec2f* row = flow.ptr<cv::Vec2f>(y);
    for (int x = 0; x < region.width; ++x) {
      const cv::Vec2f d = row[x];
      field.displacement[static_cast<size_t>(y) * region.width + x] =
          std::isfinite(d[0]) && std::isfinite(d[1]) ? Eigen::Vector2f(d[0], d[1]) : Eigen::Vector2f::Zero();
    }
  }
  return field;
}

}  // namespace mien
