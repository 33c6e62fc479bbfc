/* OpenFX message suite. Version 2 starts with version 1's only function, so a host may
 * hand out one struct for both. Written for Mien from the public OpenFX 1.4 specification. */
#ifndef MIEN_OFX_SDK_OFXMESSAGE_H
#define MIEN_OFX_SDK_OFXMESSAGE_H

#include "ofxCore.h"

#ifdef __cplusplus
extern "C" {
#endif

#define kOfxMessageSuite "OfxMessageSuite"

/* Message types. */
#define kOfxMessageFatal "OfxMessageFatal"
#define kOfxMessageError "OfxMessageError"
#define kOfxMessageWarning "OfxMessageWarning"
#define kOfxMessageMessage "OfxMessageMessage"
#define kOfxMessageLog "OfxMessageLog"
#define kOfxMessageQuestion "OfxMessageQuestion" /* answered kOfxStatReplyYes / No */

typedef struct OfxMessageSuiteV1 {
  /* printf-style; `handle` is a descriptor or instance, or NULL. */
  OfxStatus (*message)(void* handle, const char* messageType, const char* messageId,
                       const char* format, ...);
} OfxMessageSuiteV1;

typedef struct OfxMessageSuiteV2 {
  OfxStatus (*message)(void* handle, const char* messageType, const char* messageId,
                       const char* format, ...);
  /* Stays on the instance until cleared; an error one means the host cannot go on. */
  OfxStatus (*setPersistentMessage)(void* handle, const char* messageType, const char* messageId,
                                    const char* format, ...);
  OfxStatus (*clearPersistentMessage)(void* handle);
} OfxMessageSuiteV2;

#ifdef __cplusplus
}
#endif

#endif
