// The suites the host implements, one file each.
#pragma once

#include "ofxImageEffect.h"
#include "ofxMemory.h"
#include "ofxMessage.h"
#include "ofxMultiThread.h"
#include "ofxParam.h"
#include "ofxProgress.h"
#include "ofxTimeLine.h"

namespace mien::render {

const OfxImageEffectSuiteV1* image_effect_suite();
const OfxParameterSuiteV1* parameter_suite();
const OfxMemorySuiteV1* memory_suite();
const OfxMultiThreadSuiteV1* multithread_suite();
// One struct serves both versions: V2 starts with V1's only function.
const OfxMessageSuiteV2* message_suite();
const OfxProgressSuiteV1* progress_suite_v1();
const OfxProgressSuiteV2* progress_suite_v2();
const OfxTimeLineSuiteV1* timeline_suite();

// Worker threads the multithread suite runs on (set from --threads before any render).
void set_multithread_cpus(unsigned count);

}  // namespace mien::render
