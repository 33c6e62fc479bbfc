// org.mien.test.Gain: a trivial plug-in made with plugins/support/, to test the layer
// through the real ABI. Output RGB = gain x Source RGB, alpha kept, rows split over the
// host's threads, divided by "peak" (1 unless the "analyse" button measured the largest red
// value of the whole Source clip). For the error boundary's test it throws, at the frame
// "throw_at_frame", the exception "throw_kind" names.
#include <algorithm>
#include <new>
#include <stdexcept>

#include "mien/base/error.hpp"
#include "mien/ofx/analyse.hpp"
#include "mien/ofx/clip.hpp"
#include "mien/ofx/effect.hpp"
#include "mien/ofx/params.hpp"
#include "mien/ofx/threading.hpp"

namespace {

using namespace mien::ofx;

const char* const kThrowKinds[] = {"mien::Error", "std::bad_alloc", "std::runtime_error"};

class Gain : public Effect {
 public:
  explicit Gain(OfxImageEffectHandle handle)
      : Effect(handle),
        source_(handle, kOfxImageEffectSimpleSourceClipName),
        output_(handle, kOfxImageEffectOutputClipName),
        gain_(handle, "gain"),
        throw_at_(handle, "throw_at_frame"),
        throw_kind_(handle, "throw_kind"),
        peak_(handle, "peak") {}

  void changed_param(const std::string& name, const std::string& reason, double) override {
    if (!pressed(name, reason, "analyse")) return;
    float peak = 0.0f;
    const AnalyseResult result = analyse_clip(handle(), source_, "Measuring the peak", [&](double, const Image& image) {
      const PixelView& v = image.view();
      for (int y = v.bounds.y1; y < v.bounds.y2; ++y)
        for (int x = v.bounds.x1; x < v.bounds.x2; ++x) peak = std::max(peak, v.pixel(x, y)[0]);
    });
    if (result.cancelled) return;
    if (result.frames == 0 || peak <= 0.0f) throw mien::Error({}, "analyse: the Source clip has no image with red in it");
    peak_.set_value(peak);
  }

  void render(const RenderArguments& args) override {
    if (static_cast<int>(args.time) == throw_at_.value(args.time)) {
      switch (throw_kind_.value(args.time)) {
        case 0: throw mien::Error({"", static_cast<int>(args.time), "gain"}, "deliberate mien::Error");
        case 1: throw std::bad_alloc();
        default: throw std::runtime_error("deliberate std::runtime_error");
      }
    }
    const float gain = static_cast<float>(gain_.value(args.time));
    const float peak = static_cast<float>(peak_.value(args.time));
    const Image source = source_.fetch(args.time);
    const Image output = output_.fetch(args.time);
    if (!output) throw mien::Error({}, "the host gave no output image");
    const PixelView& out = output.view();
    if (out.depth != BitDepth::real || out.components != 4)
      throw mien::Error({}, "only RGBA float images are rendered");
    const PixelView* in = source ? &source.view() : nullptr;
    parallel_rows(args.window, [&](int y1, int y2) {
      for (int y = y1; y < y2; ++y)
        for (int x = args.window.x1; x < args.window.x2; ++x) {
          if (!out.contains(x, y)) continue;
          float* o = out.pixel(x, y);
          if (!in || !in->contains(x, y)) {
            o[0] = o[1] = o[2] = o[3] = 0.0f;
            continue;
          }
          const float* s = in->pixel(x, y);
          o[0] = gain * s[0] / peak;
          o[1] = gain * s[1] / peak;
          o[2] = gain * s[2] / peak;
          o[3] = s[3];
        }
    });
  }

  std::optional<Identity> is_identity(const RenderArguments& args) override {
    if (gain_.value(args.time) != 1.0 || peak_.value(args.time) != 1.0 ||
        throw_at_.value(args.time) == static_cast<int>(args.time))
      return std::nullopt;
    return Identity{kOfxImageEffectSimpleSourceClipName, args.time};
  }

 private:
  Clip source_;
  Clip output_;
  DoubleParam gain_;
  IntParam throw_at_;
  ChoiceParam throw_kind_;
  DoubleParam peak_;
};

void describe_in_context(OfxImageEffectHandle descriptor, const std::string&) {
  define_clip(descriptor, kOfxImageEffectSimpleSourceClipName);
  define_clip(descriptor, kOfxImageEffectOutputClipName);
  const ParamDefiner params(descriptor);
  params.define_double("gain", "Gain", 1.0, 0.0, 100.0, "multiplies red, green and blue");
  params.define_int("throw_at_frame", "Throw at frame", -1000000, -1000000, 1000000,
                    "test only: the frame whose render throws");
  params.define_choice("throw_kind", "Throw", choice_options(kThrowKinds), 0);
  define_analyse_button(params, "analyse", "Analyse", "measures the largest red value of the clip");
  params.define_double("peak", "Peak", 1.0, 1e-6, 1e6, "set by Analyse");
}

PluginDefinition gain_definition() {
  PluginDefinition d;
  d.identifier = "org.mien.test.Gain";
  d.label = "Gain (support layer test)";
  d.grouping = "Mien/Test";
  d.contexts = {kOfxImageEffectContextFilter, kOfxImageEffectContextGeneral};
  d.describe_in_context = describe_in_context;
  d.create = [](OfxImageEffectHandle handle) { return std::make_unique<Gain>(handle); };
  return d;
}

}  // namespace

MIEN_OFX_BUNDLE(gain_definition)
