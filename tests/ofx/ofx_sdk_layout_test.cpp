// The ABI of ofx-sdk/: every suite struct's members at the offsets the specification's
// member order gives them (one function pointer after another), every plain struct's size
// and layout, for the LP64 platforms Mien builds on (Linux x86-64). A member moved, added
// or dropped in a header fails here: hosts would call the wrong function through it.
#include <gtest/gtest.h>

#include <cstddef>

#include "ofxCore.h"
#include "ofxImageEffect.h"
#include "ofxInteract.h"
#include "ofxMemory.h"
#include "ofxMessage.h"
#include "ofxMultiThread.h"
#include "ofxParam.h"
#include "ofxPixels.h"
#include "ofxProgress.h"
#include "ofxProperty.h"
#include "ofxTimeLine.h"

namespace {

constexpr size_t kPointer = sizeof(void*);
static_assert(kPointer == 8, "the expected offsets below are for LP64");

struct Layout {
  const char* what;
  size_t actual;
  size_t expected;
};

#define MEMBER(S, M, OFFSET) {#S "::" #M, offsetof(S, M), OFFSET}
#define SIZE(S, BYTES) {"sizeof(" #S ")", sizeof(S), BYTES}

const Layout kLayouts[] = {
    MEMBER(OfxPropertySuiteV1, propSetPointer, 0 * kPointer),
    MEMBER(OfxPropertySuiteV1, propSetString, 1 * kPointer),
    MEMBER(OfxPropertySuiteV1, propSetDouble, 2 * kPointer),
    MEMBER(OfxPropertySuiteV1, propSetInt, 3 * kPointer),
    MEMBER(OfxPropertySuiteV1, propSetPointerN, 4 * kPointer),
    MEMBER(OfxPropertySuiteV1, propSetStringN, 5 * kPointer),
    MEMBER(OfxPropertySuiteV1, propSetDoubleN, 6 * kPointer),
    MEMBER(OfxPropertySuiteV1, propSetIntN, 7 * kPointer),
    MEMBER(OfxPropertySuiteV1, propGetPointer, 8 * kPointer),
    MEMBER(OfxPropertySuiteV1, propGetString, 9 * kPointer),
    MEMBER(OfxPropertySuiteV1, propGetDouble, 10 * kPointer),
    MEMBER(OfxPropertySuiteV1, propGetInt, 11 * kPointer),
    MEMBER(OfxPropertySuiteV1, propGetPointerN, 12 * kPointer),
    MEMBER(OfxPropertySuiteV1, propGetStringN, 13 * kPointer),
    MEMBER(OfxPropertySuiteV1, propGetDoubleN, 14 * kPointer),
    MEMBER(OfxPropertySuiteV1, propGetIntN, 15 * kPointer),
    MEMBER(OfxPropertySuiteV1, propReset, 16 * kPointer),
    MEMBER(OfxPropertySuiteV1, propGetDimension, 17 * kPointer),
    SIZE(OfxPropertySuiteV1, 18 * kPointer),
    MEMBER(OfxImageEffectSuiteV1, getPropertySet, 0 * kPointer),
    MEMBER(OfxImageEffectSuiteV1, getParamSet, 1 * kPointer),
    MEMBER(OfxImageEffectSuiteV1, clipDefine, 2 * kPointer),
    MEMBER(OfxImageEffectSuiteV1, clipGetHandle, 3 * kPointer),
    MEMBER(OfxImageEffectSuiteV1, clipGetPropertySet, 4 * kPointer),
    MEMBER(OfxImageEffectSuiteV1, clipGetImage, 5 * kPointer),
    MEMBER(OfxImageEffectSuiteV1, clipReleaseImage, 6 * kPointer),
    MEMBER(OfxImageEffectSuiteV1, clipGetRegionOfDefinition, 7 * kPointer),
    MEMBER(OfxImageEffectSuiteV1, abort, 8 * kPointer),
    MEMBER(OfxImageEffectSuiteV1, imageMemoryAlloc, 9 * kPointer),
    MEMBER(OfxImageEffectSuiteV1, imageMemoryFree, 10 * kPointer),
    MEMBER(OfxImageEffectSuiteV1, imageMemoryLock, 11 * kPointer),
    MEMBER(OfxImageEffectSuiteV1, imageMemoryUnlock, 12 * kPointer),
    SIZE(OfxImageEffectSuiteV1, 13 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramDefine, 0 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramGetHandle, 1 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramSetGetPropertySet, 2 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramGetPropertySet, 3 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramGetValue, 4 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramGetValueAtTime, 5 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramGetDerivative, 6 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramGetIntegral, 7 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramSetValue, 8 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramSetValueAtTime, 9 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramGetNumKeys, 10 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramGetKeyTime, 11 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramGetKeyIndex, 12 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramDeleteKey, 13 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramDeleteAllKeys, 14 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramCopy, 15 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramEditBegin, 16 * kPointer),
    MEMBER(OfxParameterSuiteV1, paramEditEnd, 17 * kPointer),
    SIZE(OfxParameterSuiteV1, 18 * kPointer),
    MEMBER(OfxMemorySuiteV1, memoryAlloc, 0 * kPointer),
    MEMBER(OfxMemorySuiteV1, memoryFree, 1 * kPointer),
    SIZE(OfxMemorySuiteV1, 2 * kPointer),
    MEMBER(OfxMultiThreadSuiteV1, multiThread, 0 * kPointer),
    MEMBER(OfxMultiThreadSuiteV1, multiThreadNumCPUs, 1 * kPointer),
    MEMBER(OfxMultiThreadSuiteV1, multiThreadIndex, 2 * kPointer),
    MEMBER(OfxMultiThreadSuiteV1, multiThreadIsSpawnedThread, 3 * kPointer),
    MEMBER(OfxMultiThreadSuiteV1, mutexCreate, 4 * kPointer),
    MEMBER(OfxMultiThreadSuiteV1, mutexDestroy, 5 * kPointer),
    MEMBER(OfxMultiThreadSuiteV1, mutexLock, 6 * kPointer),
    MEMBER(OfxMultiThreadSuiteV1, mutexUnLock, 7 * kPointer),
    MEMBER(OfxMultiThreadSuiteV1, mutexTryLock, 8 * kPointer),
    SIZE(OfxMultiThreadSuiteV1, 9 * kPointer),
    MEMBER(OfxMessageSuiteV1, message, 0 * kPointer),
    SIZE(OfxMessageSuiteV1, 1 * kPointer),
    MEMBER(OfxMessageSuiteV2, message, 0 * kPointer),
    MEMBER(OfxMessageSuiteV2, setPersistentMessage, 1 * kPointer),
    MEMBER(OfxMessageSuiteV2, clearPersistentMessage, 2 * kPointer),
    SIZE(OfxMessageSuiteV2, 3 * kPointer),
    MEMBER(OfxProgressSuiteV1, progressStart, 0 * kPointer),
    MEMBER(OfxProgressSuiteV1, progressUpdate, 1 * kPointer),
    MEMBER(OfxProgressSuiteV1, progressEnd, 2 * kPointer),
    SIZE(OfxProgressSuiteV1, 3 * kPointer),
    MEMBER(OfxProgressSuiteV2, progressStart, 0 * kPointer),
    MEMBER(OfxProgressSuiteV2, progressUpdate, 1 * kPointer),
    MEMBER(OfxProgressSuiteV2, progressEnd, 2 * kPointer),
    SIZE(OfxProgressSuiteV2, 3 * kPointer),
    MEMBER(OfxTimeLineSuiteV1, getTime, 0 * kPointer),
    MEMBER(OfxTimeLineSuiteV1, gotoTime, 1 * kPointer),
    MEMBER(OfxTimeLineSuiteV1, getTimeBounds, 2 * kPointer),
    SIZE(OfxTimeLineSuiteV1, 3 * kPointer),
    MEMBER(OfxInteractSuiteV1, interactSwapBuffers, 0 * kPointer),
    MEMBER(OfxInteractSuiteV1, interactRedraw, 1 * kPointer),
    MEMBER(OfxInteractSuiteV1, interactGetPropertySet, 2 * kPointer),
    SIZE(OfxInteractSuiteV1, 3 * kPointer),
    MEMBER(OfxHost, host, 0 * kPointer),
    MEMBER(OfxHost, fetchSuite, 1 * kPointer),
    SIZE(OfxHost, 2 * kPointer),
    MEMBER(OfxPlugin, pluginApi, 0),
    MEMBER(OfxPlugin, apiVersion, 8),
    MEMBER(OfxPlugin, pluginIdentifier, 16),
    MEMBER(OfxPlugin, pluginVersionMajor, 24),
    MEMBER(OfxPlugin, pluginVersionMinor, 28),
    MEMBER(OfxPlugin, setHost, 32),
    MEMBER(OfxPlugin, mainEntry, 40),
    SIZE(OfxPlugin, 48),
    MEMBER(OfxRectI, x1, 0),
    MEMBER(OfxRectI, y1, 4),
    MEMBER(OfxRectI, x2, 8),
    MEMBER(OfxRectI, y2, 12),
    SIZE(OfxRectI, 16),
    MEMBER(OfxRectD, x1, 0),
    MEMBER(OfxRectD, y1, 8),
    MEMBER(OfxRectD, x2, 16),
    MEMBER(OfxRectD, y2, 24),
    SIZE(OfxRectD, 32),
    MEMBER(OfxPointI, x, 0),
    MEMBER(OfxPointI, y, 4),
    SIZE(OfxPointI, 8),
    MEMBER(OfxPointD, x, 0),
    MEMBER(OfxPointD, y, 8),
    SIZE(OfxPointD, 16),
    MEMBER(OfxRangeI, min, 0),
    MEMBER(OfxRangeI, max, 4),
    SIZE(OfxRangeI, 8),
    MEMBER(OfxRangeD, min, 0),
    MEMBER(OfxRangeD, max, 8),
    SIZE(OfxRangeD, 16),
    MEMBER(OfxRGBAColourB, r, 0),
    MEMBER(OfxRGBAColourB, g, 1),
    MEMBER(OfxRGBAColourB, b, 2),
    MEMBER(OfxRGBAColourB, a, 3),
    SIZE(OfxRGBAColourB, 4),
    MEMBER(OfxRGBAColourS, r, 0),
    MEMBER(OfxRGBAColourS, g, 2),
    MEMBER(OfxRGBAColourS, b, 4),
    MEMBER(OfxRGBAColourS, a, 6),
    SIZE(OfxRGBAColourS, 8),
    MEMBER(OfxRGBAColourF, r, 0),
    MEMBER(OfxRGBAColourF, g, 4),
    MEMBER(OfxRGBAColourF, b, 8),
    MEMBER(OfxRGBAColourF, a, 12),
    SIZE(OfxRGBAColourF, 16),
    MEMBER(OfxRGBAColourD, r, 0),
    MEMBER(OfxRGBAColourD, g, 8),
    MEMBER(OfxRGBAColourD, b, 16),
    MEMBER(OfxRGBAColourD, a, 24),
    SIZE(OfxRGBAColourD, 32),
    MEMBER(OfxRGBColourB, r, 0),
    MEMBER(OfxRGBColourB, g, 1),
    MEMBER(OfxRGBColourB, b, 2),
    SIZE(OfxRGBColourB, 3),
    MEMBER(OfxRGBColourS, r, 0),
    MEMBER(OfxRGBColourS, g, 2),
    MEMBER(OfxRGBColourS, b, 4),
    SIZE(OfxRGBColourS, 6),
    MEMBER(OfxRGBColourF, r, 0),
    MEMBER(OfxRGBColourF, g, 4),
    MEMBER(OfxRGBColourF, b, 8),
    SIZE(OfxRGBColourF, 12),
    MEMBER(OfxRGBColourD, r, 0),
    MEMBER(OfxRGBColourD, g, 8),
    MEMBER(OfxRGBColourD, b, 16),
    SIZE(OfxRGBColourD, 24),
    MEMBER(OfxYUVAColourB, y, 0),
    MEMBER(OfxYUVAColourB, u, 1),
    MEMBER(OfxYUVAColourB, v, 2),
    MEMBER(OfxYUVAColourB, a, 3),
    SIZE(OfxYUVAColourB, 4),
    MEMBER(OfxYUVAColourS, y, 0),
    MEMBER(OfxYUVAColourS, u, 2),
    MEMBER(OfxYUVAColourS, v, 4),
    MEMBER(OfxYUVAColourS, a, 6),
    SIZE(OfxYUVAColourS, 8),
    MEMBER(OfxYUVAColourF, y, 0),
    MEMBER(OfxYUVAColourF, u, 4),
    MEMBER(OfxYUVAColourF, v, 8),
    MEMBER(OfxYUVAColourF, a, 12),
    SIZE(OfxYUVAColourF, 16),
};

TEST(OfxSdkLayout, MembersAndSizesAsSpecified) {
  for (const auto& row : kLayouts) EXPECT_EQ(row.actual, row.expected) << row.what;
}

TEST(OfxSdkLayout, TableSize) {
  // 141 member offsets and 30 struct sizes.
  EXPECT_EQ(sizeof(kLayouts) / sizeof(kLayouts[0]), 171u);
}

// The V2 message suite must start like V1, so that one struct can serve both.
TEST(OfxSdkLayout, MessageSuiteV2ExtendsV1) {
  EXPECT_EQ(offsetof(OfxMessageSuiteV2, message), offsetof(OfxMessageSuiteV1, message));
}

}  // namespace
