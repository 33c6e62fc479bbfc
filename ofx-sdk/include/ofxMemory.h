/* OpenFX memory suite: general allocations from the host (images have their own, in the
 * image effect suite). Written for Mien from the public OpenFX 1.4 specification. */
#ifndef MIEN_OFX_SDK_OFXMEMORY_H
#define MIEN_OFX_SDK_OFXMEMORY_H

#include "ofxCore.h"

#ifdef __cplusplus
extern "C" {
#endif

#define kOfxMemorySuite "OfxMemorySuite"

typedef struct OfxMemorySuiteV1 {
  /* `handle` is the instance to charge, or NULL; the block is aligned for any use. */
  OfxStatus (*memoryAlloc)(void* handle, size_t nBytes, void** allocatedData);
  OfxStatus (*memoryFree)(void* allocatedData);
} OfxMemorySuiteV1;

#ifdef __cplusplus
}
#endif

#endif
