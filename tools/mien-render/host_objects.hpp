// The objects behind the handles the host gives plug-ins: effects (descriptors and
// instances), their clips and parameters, and fetched images. Every handle is checked
// against a magic number before use, so a stale or foreign handle is refused with
// kOfxStatErrBadHandle instead of crashing the host.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "host_image.hpp"
#include "ofxImageEffect.h"
#include "property_set.hpp"

namespace mien::render {

class Effect;
class Plugin;

// A parameter: its properties, and in an instance its value (numbers or text) and key
// frames. Numeric values interpolate linearly between keys and hold outside them.
class Param {
 public:
  Param(std::string type, std::string name);
  OfxParamHandle handle() { return reinterpret_cast<OfxParamHandle>(this); }
  static Param* from(OfxParamHandle handle);

  const std::string& type() const { return type_; }
  const std::string& name() const { return name_; }
  PropertySet& props() { return props_; }
  const PropertySet& props() const { return props_; }

  int dimension() const;       // numbers the value holds: 0 (none), 1 to 4
  bool is_integer() const;     // integer, boolean, choice and the 2D/3D integers
  bool is_text() const;        // string and custom
  void reset_to_default();     // value from kOfxParamPropDefault, no keys

  std::vector<double> value_at(double time) const;
  std::string text() const;
  // Points into the stored text: valid until the text changes (what plug-ins are promised).
  const char* text_c_str() const;
  void set_value(std::vector<double> value);
  void set_key(double time, std::vector<double> value);
  void set_text(std::string text);
  std::map<double, std::vector<double>> keys() const;
  void set_keys(std::map<double, std::vector<double>> keys);

 private:
  static constexpr unsigned kMagic = 0x0f3a9e52u;
  unsigned magic_ = kMagic;
  std::string type_;
  std::string name_;
  PropertySet props_;
  mutable std::mutex mutex_;
  std::vector<double> value_;
  std::string text_;
  std::map<double, std::vector<double>> keys_;
};

class ParamSet {
 public:
  explicit ParamSet(Effect* owner) : owner_(owner) {}
  OfxParamSetHandle handle() { return reinterpret_cast<OfxParamSetHandle>(this); }
  static ParamSet* from(OfxParamSetHandle handle);

  Effect* owner() const { return owner_; }
  Param* find(const std::string& name);
  Param* add(const std::string& type, const std::string& name);
  const std::vector<std::unique_ptr<Param>>& params() const { return params_; }

 private:
  static constexpr unsigned kMagic = 0x0f3a9e53u;
  unsigned magic_ = kMagic;
  Effect* owner_;
  std::vector<std::unique_ptr<Param>> params_;
};

// Where an instance's clips get their images: the renderer.
class ClipSource {
 public:
  virtual ~ClipSource() = default;
  virtual OfxStatus get_image(Effect& instance, const std::string& clip, double time,
                              OfxPropertySetHandle* image) = 0;
  virtual OfxStatus region_of_definition(Effect& instance, const std::string& clip, double time,
                                         OfxRectD* rod) = 0;
};

class Clip {
 public:
  Clip(Effect* owner, std::string name);
  OfxImageClipHandle handle() { return reinterpret_cast<OfxImageClipHandle>(this); }
  static Clip* from(OfxImageClipHandle handle);

  Effect* owner() const { return owner_; }
  const std::string& name() const { return name_; }
  PropertySet& props() { return props_; }
  bool is_output() const { return name_ == kOfxImageEffectOutputClipName; }

 private:
  static constexpr unsigned kMagic = 0x0f3a9e54u;
  unsigned magic_ = kMagic;
  Effect* owner_;
  std::string name_;
  PropertySet props_;
};

// A plug-in descriptor (describe), a context descriptor (describe in context) or an
// instance. They share the suite functions, so they share this type.
class Effect {
 public:
  enum class Kind { descriptor, context_descriptor, instance };
  Effect(Kind kind, Plugin* plugin);
  OfxImageEffectHandle handle() { return reinterpret_cast<OfxImageEffectHandle>(this); }
  static Effect* from(const void* handle);

  Kind kind() const { return kind_; }
  Plugin* plugin() const { return plugin_; }
  PropertySet& props() { return props_; }
  ParamSet& params() { return params_; }
  Clip* find_clip(const std::string& name);
  Clip* add_clip(const std::string& name);
  const std::vector<std::unique_ptr<Clip>>& clips() const { return clips_; }

  // Instances: the graph node it renders (for messages) and where its clips read.
  std::string node_name;
  ClipSource* source = nullptr;
  std::mutex render_mutex;  // held around render when the plug-in is only instance safe

  // Persistent message (message suite V2).
  void set_persistent_message(const std::string& type, const std::string& text);
  void clear_persistent_message();
  std::optional<std::pair<std::string, std::string>> persistent_message() const;

 private:
  static constexpr unsigned kMagic = 0x0f3a9e55u;
  unsigned magic_ = kMagic;
  Kind kind_;
  Plugin* plugin_;
  PropertySet props_;
  ParamSet params_;
  std::vector<std::unique_ptr<Clip>> clips_;
  mutable std::mutex message_mutex_;
  std::optional<std::pair<std::string, std::string>> persistent_;
};

// A fetched image: the property set the plug-in reads, keeping the pixels alive until
// clipReleaseImage.
struct ImageHandle {
  PropertySet props;
  std::shared_ptr<HostImage> pixels;
};
OfxPropertySetHandle register_image(std::shared_ptr<HostImage> pixels, const OfxRectD& rod);
// false when `handle` is not a live fetched image.
bool release_image(OfxPropertySetHandle handle);

}  // namespace mien::render
