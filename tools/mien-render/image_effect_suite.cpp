// Image effect suite: effects' property and parameter sets, clips, images (from the
// renderer, through the instance's ClipSource) and image memory.
#include <cstdlib>
#include <mutex>
#include <set>

#include "host_objects.hpp"
#include "suites.hpp"

namespace mien::render {

namespace {

void set_clip_defaults(Clip& clip) {
  PropertySet& p = clip.props();
  p.set_string(kOfxPropType, {kOfxTypeClip});
  p.set_string(kOfxPropName, {clip.name()});
  p.set_string(kOfxPropLabel, {clip.name()});
  p.set_string(kOfxPropShortLabel, {clip.name()});
  p.set_string(kOfxPropLongLabel, {clip.name()});
  p.set_string(kOfxImageEffectPropSupportedComponents, {});
  p.set_int(kOfxImageEffectPropTemporalClipAccess, {0});
  p.set_int(kOfxImageClipPropOptional, {0});
  p.set_int(kOfxImageClipPropIsMask, {0});
  p.set_string(kOfxImageClipPropFieldExtraction, {kOfxImageFieldDoubled});
  p.set_int(kOfxImageEffectPropSupportsTiles, {1});
}

OfxStatus get_property_set(OfxImageEffectHandle handle, OfxPropertySetHandle* props) {
  Effect* effect = Effect::from(handle);
  if (!effect || !props) return kOfxStatErrBadHandle;
  *props = effect->props().handle();
  return kOfxStatOK;
}

OfxStatus get_param_set(OfxImageEffectHandle handle, OfxParamSetHandle* params) {
  Effect* effect = Effect::from(handle);
  if (!effect || !params) return kOfxStatErrBadHandle;
  *params = effect->params().handle();
  return kOfxStatOK;
}

OfxStatus clip_define(OfxImageEffectHandle handle, const char* name, OfxPropertySetHandle* props) {
  Effect* effect = Effect::from(handle);
  if (!effect || effect->kind() != Effect::Kind::context_descriptor || !name)
    return kOfxStatErrBadHandle;
  Clip* clip = effect->find_clip(name);
  if (!clip) {
    clip = effect->add_clip(name);
    set_clip_defaults(*clip);
  }
  if (props) *props = clip->props().handle();
  return kOfxStatOK;
}

OfxStatus clip_get_handle(OfxImageEffectHandle handle, const char* name, OfxImageClipHandle* out,
                          OfxPropertySetHandle* props) {
  Effect* effect = Effect::from(handle);
  if (!effect || effect->kind() != Effect::Kind::instance || !name || !out)
    return kOfxStatErrBadHandle;
  Clip* clip = effect->find_clip(name);
  if (!clip) return kOfxStatErrUnknown;
  *out = clip->handle();
  if (props) *props = clip->props().handle();
  return kOfxStatOK;
}

OfxStatus clip_get_property_set(OfxImageClipHandle handle, OfxPropertySetHandle* props) {
  Clip* clip = Clip::from(handle);
  if (!clip || !props) return kOfxStatErrBadHandle;
  *props = clip->props().handle();
  return kOfxStatOK;
}

// The region argument may only narrow what is fetched; this host always gives the whole
// region of definition, which the specification allows ("at least as big").
OfxStatus clip_get_image(OfxImageClipHandle handle, OfxTime time, const OfxRectD*,
                         OfxPropertySetHandle* image) {
  Clip* clip = Clip::from(handle);
  if (!clip || !image) return kOfxStatErrBadHandle;
  *image = nullptr;
  Effect* effect = clip->owner();
  if (!effect || !effect->source) return kOfxStatErrBadHandle;
  return effect->source->get_image(*effect, clip->name(), time, image);
}

OfxStatus clip_release_image(OfxPropertySetHandle image) {
  return release_image(image) ? kOfxStatOK : kOfxStatErrBadHandle;
}

OfxStatus clip_get_region_of_definition(OfxImageClipHandle handle, OfxTime time, OfxRectD* rod) {
  Clip* clip = Clip::from(handle);
  if (!clip || !rod) return kOfxStatErrBadHandle;
  Effect* effect = clip->owner();
  if (!effect || !effect->source) return kOfxStatErrBadHandle;
  return effect->source->region_of_definition(*effect, clip->name(), time, rod);
}

int abort_render(OfxImageEffectHandle) { return 0; }

// Image memory: never moved, so locking only counts.
struct ImageMemory {
  void* data = nullptr;
  int locks = 0;
};
std::mutex g_memory_mutex;
std::set<ImageMemory*>& memories() {
  static std::set<ImageMemory*> all;
  return all;
}

OfxStatus image_memory_alloc(OfxImageEffectHandle, size_t bytes, OfxImageMemoryHandle* out) {
  if (!out) return kOfxStatErrBadHandle;
  *out = nullptr;
  const size_t rounded = (std::max<size_t>(bytes, 1) + 63) / 64 * 64;
  void* data = std::aligned_alloc(64, rounded);
  if (!data) return kOfxStatErrMemory;
  auto* memory = new ImageMemory{data, 0};
  std::lock_guard<std::mutex> lock(g_memory_mutex);
  memories().insert(memory);
  *out = reinterpret_cast<OfxImageMemoryHandle>(memory);
  return kOfxStatOK;
}

OfxStatus image_memory_free(OfxImageMemoryHandle handle) {
  auto* memory = reinterpret_cast<ImageMemory*>(handle);
  std::lock_guard<std::mutex> lock(g_memory_mutex);
  if (!memories().erase(memory)) return kOfxStatErrBadHandle;
  std::free(memory->data);
  delete memory;
  return kOfxStatOK;
}

OfxStatus image_memory_lock(OfxImageMemoryHandle handle, void** data) {
  auto* memory = reinterpret_cast<ImageMemory*>(handle);
  std::lock_guard<std::mutex> lock(g_memory_mutex);
  if (!memories().count(memory)) {
    if (data) *data = nullptr;
    return kOfxStatErrBadHandle;
  }
  ++memory->locks;
  if (data) *data = memory->data;
  return kOfxStatOK;
}

OfxStatus image_memory_unlock(OfxImageMemoryHandle handle) {
  auto* memory = reinterpret_cast<ImageMemory*>(handle);
  std::lock_guard<std::mutex> lock(g_memory_mutex);
  if (!memories().count(memory)) return kOfxStatErrBadHandle;
  if (memory->locks > 0) --memory->locks;
  return kOfxStatOK;
}

const OfxImageEffectSuiteV1 kSuite = {
    get_property_set,   get_param_set,      clip_define,
    clip_get_handle,    clip_get_property_set, clip_get_image,
    clip_release_image, clip_get_region_of_definition, abort_render,
    image_memory_alloc, image_memory_free,  image_memory_lock,
    image_memory_unlock,
};

}  // namespace

const OfxImageEffectSuiteV1* image_effect_suite() { return &kSuite; }

}  // namespace mien::render
