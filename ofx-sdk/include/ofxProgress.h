/* OpenFX progress suite. progressUpdate answers kOfxStatReplyNo when the user cancelled.
 * Written for Mien from the public OpenFX 1.4 specification (see ofxCore.h). */
#ifndef MIEN_OFX_SDK_OFXPROGRESS_H
#define MIEN_OFX_SDK_OFXPROGRESS_H

#include "ofxCore.h"

#ifdef __cplusplus
extern "C" {
#endif

#define kOfxProgressSuite "OfxProgressSuite"

typedef struct OfxProgressSuiteV1 {
  OfxStatus (*progressStart)(void* effectInstance, const char* label);
  OfxStatus (*progressUpdate)(void* effectInstance, double progress); /* progress in [0, 1] */
  OfxStatus (*progressEnd)(void* effectInstance);
} OfxProgressSuiteV1;

/* Version 2 adds a message id to the start (for translated resources). */
typedef struct OfxProgressSuiteV2 {
  OfxStatus (*progressStart)(void* effectInstance, const char* message, const char* messageid);
  OfxStatus (*progressUpdate)(void* effectInstance, double progress);
  OfxStatus (*progressEnd)(void* effectInstance);
} OfxProgressSuiteV2;

#ifdef __cplusplus
}
#endif

#endif
