/* OpenFX multithread suite: run a function on N host threads, and mutexes.
 * Written for Mien from the public OpenFX 1.4 specification (see ofxCore.h). */
#ifndef MIEN_OFX_SDK_OFXMULTITHREAD_H
#define MIEN_OFX_SDK_OFXMULTITHREAD_H

#include "ofxCore.h"

#ifdef __cplusplus
extern "C" {
#endif

#define kOfxMultiThreadSuite "OfxMultiThreadSuite"

typedef struct OfxMutex* OfxMutexHandle;

/* Called once per thread with that thread's index in [0, threadMax). */
typedef void(OfxThreadFunctionV1)(unsigned int threadIndex, unsigned int threadMax,
                                  void* customArg);

typedef struct OfxMultiThreadSuiteV1 {
  /* Returns once every thread has returned; not re-entrant (kOfxStatErrExists). */
  OfxStatus (*multiThread)(OfxThreadFunctionV1 func, unsigned int nThreads, void* customArg);
  OfxStatus (*multiThreadNumCPUs)(unsigned int* nCPUs);
  OfxStatus (*multiThreadIndex)(unsigned int* threadIndex); /* 0 outside multiThread */
  int (*multiThreadIsSpawnedThread)(void);
  OfxStatus (*mutexCreate)(OfxMutexHandle* mutex, int lockCount);
  OfxStatus (*mutexDestroy)(const OfxMutexHandle mutex);
  OfxStatus (*mutexLock)(const OfxMutexHandle mutex);
  OfxStatus (*mutexUnLock)(const OfxMutexHandle mutex);
  OfxStatus (*mutexTryLock)(const OfxMutexHandle mutex); /* kOfxStatFailed when taken */
} OfxMultiThreadSuiteV1;

#ifdef __cplusplus
}
#endif

#endif
