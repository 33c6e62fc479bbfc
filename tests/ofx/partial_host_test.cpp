// The support layer against hosts that hand out fewer suites than it would like: a plug-in
// made with it (the Gain test bundle) is loaded into a minimal host written here, which
// returns NULL for every suite, then only some. Each action must answer with a status
// (kOfxStatErrMissingHostFeature) instead of dereferencing a NULL suite.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <string>

#include "ofxImageEffect.h"
#include "property_set.hpp"  // the host's own property sets (tools/mien-render)

namespace {

using mien::render::PropertySet;

struct FakeHost {
  bool property = false;
  bool image_effect = false;
};
FakeHost g_offer;
PropertySet g_host_props;
std::map<std::string, PropertySet> g_clips;
PropertySet g_descriptor;

OfxStatus get_property_set(OfxImageEffectHandle, OfxPropertySetHandle* props) {
  *props = g_descriptor.handle();
  return kOfxStatOK;
}
OfxStatus get_param_set(OfxImageEffectHandle, OfxParamSetHandle* set) {
  *set = reinterpret_cast<OfxParamSetHandle>(&g_descriptor);
  return kOfxStatOK;
}
OfxStatus clip_define(OfxImageEffectHandle, const char* name, OfxPropertySetHandle* props) {
  *props = g_clips[name].handle();
  return kOfxStatOK;
}

// Only what describing needs; the rest stays NULL, which the plug-in must not reach.
OfxImageEffectSuiteV1 make_effect_suite() {
  OfxImageEffectSuiteV1 suite;
  std::memset(&suite, 0, sizeof suite);
  suite.getPropertySet = get_property_set;
  suite.getParamSet = get_param_set;
  suite.clipDefine = clip_define;
  return suite;
}
const OfxImageEffectSuiteV1 g_effect_suite = make_effect_suite();

const void* fetch_suite(OfxPropertySetHandle, const char* name, int version) {
  if (version != 1) return nullptr;
  if (g_offer.property && !std::strcmp(name, kOfxPropertySuite)) return mien::render::property_suite();
  if (g_offer.image_effect && !std::strcmp(name, kOfxImageEffectSuite)) return &g_effect_suite;
  return nullptr;  // no parameter, message, progress, multithread... suite
}

OfxHost g_host{g_host_props.handle(), fetch_suite};

class PartialHost : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string path = std::string(MIEN_OFX_PLUGIN_DIR) +
                             "/MienTestGain.ofx.bundle/Contents/Linux-x86-64/MienTestGain.ofx";
    // RTLD_LOCAL and a fresh load per test binary: the layer's suite pointers are per bundle.
    library_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(library_, nullptr) << dlerror();
    auto get = reinterpret_cast<OfxPlugin* (*)(int)>(dlsym(library_, "OfxGetPlugin"));
    ASSERT_NE(get, nullptr);
    plugin_ = get(0);
    ASSERT_NE(plugin_, nullptr);
    plugin_->setHost(&g_host);
  }
  OfxStatus act(const char* action, OfxPropertySetHandle in = nullptr) {
    return plugin_->mainEntry(action, &g_descriptor, in, nullptr);
  }
  void* library_ = nullptr;
  OfxPlugin* plugin_ = nullptr;
};

TEST_F(PartialHost, NoSuitesAtAll) {
  g_offer = {false, false};
  EXPECT_EQ(act(kOfxActionLoad), kOfxStatErrMissingHostFeature);
  // A host that goes on anyway gets statuses, not a crash.
  EXPECT_EQ(act(kOfxActionDescribe), kOfxStatErrMissingHostFeature);
  EXPECT_EQ(act(kOfxImageEffectActionRender), kOfxStatErrMissingHostFeature);
}

TEST_F(PartialHost, NoParameterOrMessageSuite) {
  g_offer = {true, true};
  ASSERT_EQ(act(kOfxActionLoad), kOfxStatOK);
  ASSERT_EQ(act(kOfxActionDescribe), kOfxStatOK);
  EXPECT_EQ(g_descriptor.get_string(kOfxPropLabel, 0, ""), "Gain (support layer test)");
  // Describing the clips works; the parameters need the missing suite.
  PropertySet in;
  in.set_string(kOfxImageEffectPropContext, {kOfxImageEffectContextFilter});
  EXPECT_EQ(act(kOfxImageEffectActionDescribeInContext, in.handle()), kOfxStatErrMissingHostFeature);
  EXPECT_EQ(g_clips[kOfxImageEffectSimpleSourceClipName].get_string(
                kOfxImageEffectPropSupportedComponents, 0, ""),
            kOfxImageComponentRGBA);
}

}  // namespace
