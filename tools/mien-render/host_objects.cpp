#include "host_objects.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace mien::render {

Param::Param(std::string type, std::string name) : type_(std::move(type)), name_(std::move(name)) {}

Param* Param::from(OfxParamHandle handle) {
  auto* p = reinterpret_cast<Param*>(handle);
  return p && p->magic_ == kMagic ? p : nullptr;
}

int Param::dimension() const {
  if (type_ == kOfxParamTypeInteger || type_ == kOfxParamTypeDouble ||
      type_ == kOfxParamTypeBoolean || type_ == kOfxParamTypeChoice)
    return 1;
  if (type_ == kOfxParamTypeDouble2D || type_ == kOfxParamTypeInteger2D) return 2;
  if (type_ == kOfxParamTypeDouble3D || type_ == kOfxParamTypeInteger3D ||
      type_ == kOfxParamTypeRGB)
    return 3;
  if (type_ == kOfxParamTypeRGBA) return 4;
  return 0;
}

bool Param::is_integer() const {
  return type_ == kOfxParamTypeInteger || type_ == kOfxParamTypeBoolean ||
         type_ == kOfxParamTypeChoice || type_ == kOfxParamTypeInteger2D ||
         type_ == kOfxParamTypeInteger3D;
}

bool Param::is_text() const { return type_ == kOfxParamTypeString || type_ == kOfxParamTypeCustom; }

void Param::reset_to_default() {
  std::lock_guard<std::mutex> lock(mutex_);
  keys_.clear();
  if (is_text()) {
    text_ = props_.get_string(kOfxParamPropDefault, 0, "");
    return;
  }
  value_.assign(dimension(), 0.0);
  for (int i = 0; i < dimension(); ++i) value_[i] = props_.get_double(kOfxParamPropDefault, i, 0.0);
}

std::vector<double> Param::value_at(double time) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (keys_.empty()) return value_;
  auto after = keys_.lower_bound(time);
  if (after == keys_.begin()) return after->second;
  if (after == keys_.end()) return std::prev(after)->second;
  if (after->first == time) return after->second;
  auto before = std::prev(after);
  const double u = (time - before->first) / (after->first - before->first);
  std::vector<double> value(before->second.size());
  for (size_t i = 0; i < value.size(); ++i)
    value[i] = before->second[i] + u * (after->second[i] - before->second[i]);
  // Integer parameters animate in steps of whole numbers, rounded as hosts do.
  if (is_integer())
    for (double& v : value) v = std::floor(v + 0.5);
  return value;
}

std::string Param::text() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return text_;
}

const char* Param::text_c_str() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return text_.c_str();
}

void Param::set_value(std::vector<double> value) {
  std::lock_guard<std::mutex> lock(mutex_);
  value_ = std::move(value);
}

void Param::set_key(double time, std::vector<double> value) {
  std::lock_guard<std::mutex> lock(mutex_);
  keys_[time] = std::move(value);
}

void Param::set_text(std::string text) {
  std::lock_guard<std::mutex> lock(mutex_);
  text_ = std::move(text);
}

std::map<double, std::vector<double>> Param::keys() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return keys_;
}

void Param::set_keys(std::map<double, std::vector<double>> keys) {
  std::lock_guard<std::mutex> lock(mutex_);
  keys_ = std::move(keys);
}

ParamSet* ParamSet::from(OfxParamSetHandle handle) {
  auto* p = reinterpret_cast<ParamSet*>(handle);
  return p && p->magic_ == kMagic ? p : nullptr;
}

Param* ParamSet::find(const std::string& name) {
  for (auto& p : params_)
    if (p->name() == name) return p.get();
  return nullptr;
}

Param* ParamSet::add(const std::string& type, const std::string& name) {
  params_.push_back(std::make_unique<Param>(type, name));
  return params_.back().get();
}

Clip::Clip(Effect* owner, std::string name) : owner_(owner), name_(std::move(name)) {}

Clip* Clip::from(OfxImageClipHandle handle) {
  auto* c = reinterpret_cast<Clip*>(handle);
  return c && c->magic_ == kMagic ? c : nullptr;
}

Effect::Effect(Kind kind, Plugin* plugin) : kind_(kind), plugin_(plugin), params_(this) {}

Effect* Effect::from(const void* handle) {
  auto* e = reinterpret_cast<Effect*>(const_cast<void*>(handle));
  return e && e->magic_ == kMagic ? e : nullptr;
}

Clip* Effect::find_clip(const std::string& name) {
  for (auto& c : clips_)
    if (c->name() == name) return c.get();
  return nullptr;
}

Clip* Effect::add_clip(const std::string& name) {
  clips_.push_back(std::make_unique<Clip>(this, name));
  return clips_.back().get();
}

void Effect::set_persistent_message(const std::string& type, const std::string& text) {
  std::lock_guard<std::mutex> lock(message_mutex_);
  persistent_ = std::make_pair(type, text);
}

void Effect::clear_persistent_message() {
  std::lock_guard<std::mutex> lock(message_mutex_);
  persistent_.reset();
}

std::optional<std::pair<std::string, std::string>> Effect::persistent_message() const {
  std::lock_guard<std::mutex> lock(message_mutex_);
  return persistent_;
}

namespace {

std::mutex g_images_mutex;
std::set<ImageHandle*>& live_images() {
  static std::set<ImageHandle*> images;
  return images;
}

}  // namespace

OfxPropertySetHandle register_image(std::shared_ptr<HostImage> pixels, const OfxRectD& rod) {
  auto handle = std::make_unique<ImageHandle>();
  PropertySet& p = handle->props;
  const double scale = pixels->render_scale;
  const double par = pixels->pixel_aspect;
  p.set_string(kOfxPropType, {kOfxTypeImage});
  p.set_string(kOfxImageEffectPropPixelDepth, {kOfxBitDepthFloat});
  p.set_string(kOfxImageEffectPropComponents, {component_name(pixels->components)});
  p.set_string(kOfxImageEffectPropPreMultiplication, {pixels->premultiplication});
  p.set_double(kOfxImageEffectPropRenderScale, {scale, scale});
  p.set_double(kOfxImagePropPixelAspectRatio, {par});
  p.set_pointer(kOfxImagePropData, {pixels->data});
  const OfxRectI& b = pixels->bounds;
  p.set_int(kOfxImagePropBounds, {b.x1, b.y1, b.x2, b.y2});
  p.set_int(kOfxImagePropRegionOfDefinition,
            {static_cast<int>(std::floor(rod.x1 * scale / par)),
             static_cast<int>(std::floor(rod.y1 * scale)),
             static_cast<int>(std::ceil(rod.x2 * scale / par)),
             static_cast<int>(std::ceil(rod.y2 * scale))});
  p.set_int(kOfxImagePropRowBytes, {static_cast<int>(pixels->row_bytes)});
  p.set_string(kOfxImagePropField, {kOfxImageFieldNone});
  p.set_string(kOfxImagePropUniqueIdentifier, {pixels->unique_id});
  handle->pixels = std::move(pixels);
  std::lock_guard<std::mutex> lock(g_images_mutex);
  ImageHandle* raw = handle.release();
  live_images().insert(raw);
  return raw->props.handle();
}

bool release_image(OfxPropertySetHandle handle) {
  PropertySet* set = PropertySet::from(handle);
  if (!set) return false;
  std::lock_guard<std::mutex> lock(g_images_mutex);
  for (ImageHandle* image : live_images()) {
    if (&image->props == set) {
      live_images().erase(image);
      delete image;
      return true;
    }
  }
  return false;
}

}  // namespace mien::render
