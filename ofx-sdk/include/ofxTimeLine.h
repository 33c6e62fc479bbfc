/* OpenFX timeline suite: the host's current time and bounds, as the effect sees them.
 * Written for Mien from the public OpenFX 1.4 specification (see ofxCore.h). */
#ifndef MIEN_OFX_SDK_OFXTIMELINE_H
#define MIEN_OFX_SDK_OFXTIMELINE_H

#include "ofxCore.h"

#ifdef __cplusplus
extern "C" {
#endif

#define kOfxTimeLineSuite "OfxTimeLineSuite"

typedef struct OfxTimeLineSuiteV1 {
  OfxStatus (*getTime)(void* instance, double* time);
  OfxStatus (*gotoTime)(void* instance, double time);
  OfxStatus (*getTimeBounds)(void* instance, double* firstTime, double* lastTime);
} OfxTimeLineSuiteV1;

#ifdef __cplusplus
}
#endif

#endif
