/* OpenFX core: the two structs a host and a plug-in exchange first, status codes, time,
 * ranges, rectangles and the actions every plug-in API shares.
 *
 * Written for Mien from the public OpenFX 1.4 specification. Names, strings, numbers and
 * struct member order are the specification's (they are the ABI); the wording is ours.
 * The layout of every struct here is checked by tests/ofx/ofx_sdk_layout_test.cpp and
 * every string by tests/ofx/ofx_sdk_strings_test.cpp. */
#ifndef MIEN_OFX_SDK_OFXCORE_H
#define MIEN_OFX_SDK_OFXCORE_H

#include <limits.h>
#include <stddef.h>

#include "ofxPixels.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Plug-in binaries mark their two entry points with this. On Linux and macOS it only
 * says "defined elsewhere"; export control is the build's business (visibility). */
#if defined(_WIN32) || defined(_WIN64)
#define OfxExport extern __declspec(dllexport)
#else
#define OfxExport extern
#endif

/* Opaque: the host decides what a property set is. */
typedef struct OfxPropertySetStruct* OfxPropertySetHandle;

typedef int OfxStatus;

/* Handed to the plug-in's setHost: the host's own property set and the function that
 * returns suites by name and version (NULL when the host has no such suite). */
typedef struct OfxHost {
  OfxPropertySetHandle host;
  const void* (*fetchSuite)(OfxPropertySetHandle host, const char* suiteName, int suiteVersion);
} OfxHost;

/* The one function through which the host sends every action. `handle` is the object the
 * action is about (descriptor or instance, cast by the plug-in). */
typedef OfxStatus(OfxPluginEntryPoint)(const char* action, const void* handle,
                                       OfxPropertySetHandle inArgs, OfxPropertySetHandle outArgs);

/* What a binary says about each plug-in it holds. */
typedef struct OfxPlugin {
  const char* pluginApi;         /* e.g. kOfxImageEffectPluginApi */
  int apiVersion;                /* version of that API */
  const char* pluginIdentifier;  /* reverse-domain, unique among plug-ins of that API */
  unsigned int pluginVersionMajor;
  unsigned int pluginVersionMinor;
  void (*setHost)(OfxHost* host); /* called first; must not call back into the host */
  OfxPluginEntryPoint* mainEntry;
} OfxPlugin;

/* Actions every plug-in receives. */
#define kOfxActionLoad "OfxActionLoad"
#define kOfxActionDescribe "OfxActionDescribe"
#define kOfxActionUnload "OfxActionUnload"
#define kOfxActionPurgeCaches "OfxActionPurgeCaches"
#define kOfxActionSyncPrivateData "OfxActionSyncPrivateData"
#define kOfxActionCreateInstance "OfxActionCreateInstance"
#define kOfxActionDestroyInstance "OfxActionDestroyInstance"
#define kOfxActionInstanceChanged "OfxActionInstanceChanged"
#define kOfxActionBeginInstanceChanged "OfxActionBeginInstanceChanged"
#define kOfxActionEndInstanceChanged "OfxActionEndInstanceChanged"
#define kOfxActionBeginInstanceEdit "OfxActionBeginInstanceEdit"
#define kOfxActionEndInstanceEdit "OfxActionEndInstanceEdit"

/* The entry points a plug-in binary exports. OfxSetHost is optional (1.4): a host looks
 * it up and calls it, if present, before OfxGetNumberOfPlugins. */
OfxExport OfxPlugin* OfxGetPlugin(int nth);
OfxExport int OfxGetNumberOfPlugins(void);
OfxExport OfxStatus OfxSetHost(const OfxHost* host);

/* General properties. */
#define kOfxPropAPIVersion "OfxPropAPIVersion"
#define kOfxPropTime "OfxPropTime"
#define kOfxPropIsInteractive "OfxPropIsInteractive"
#define kOfxPluginPropFilePath "OfxPluginPropFilePath"
#define kOfxPropInstanceData "OfxPropInstanceData"
#define kOfxPropType "OfxPropType"
#define kOfxPropName "OfxPropName"
#define kOfxPropVersion "OfxPropVersion"
#define kOfxPropVersionLabel "OfxPropVersionLabel"
#define kOfxPropPluginDescription "OfxPropPluginDescription"
#define kOfxPropLabel "OfxPropLabel"
#define kOfxPropIcon "OfxPropIcon"
#define kOfxPropShortLabel "OfxPropShortLabel"
#define kOfxPropLongLabel "OfxPropLongLabel"
#define kOfxPropChangeReason "OfxPropChangeReason"
#define kOfxPropEffectInstance "OfxPropEffectInstance"
#define kOfxPropHostOSHandle "OfxPropHostOSHandle"

/* Values of kOfxPropChangeReason. */
#define kOfxChangeUserEdited "OfxChangeUserEdited"
#define kOfxChangePluginEdited "OfxChangePluginEdited"
#define kOfxChangeTime "OfxChangeTime"

/* Time is in frames, as a double so that fields and retimes can fall between frames. */
typedef double OfxTime;

typedef struct OfxRangeI {
  int min, max;
} OfxRangeI;

typedef struct OfxRangeD {
  double min, max;
} OfxRangeD;

typedef struct OfxPointI {
  int x, y;
} OfxPointI;

typedef struct OfxPointD {
  double x, y;
} OfxPointD;

/* An unbounded rectangle has these as its minimum and maximum corners. */
#define kOfxFlagInfiniteMax INT_MAX
#define kOfxFlagInfiniteMin INT_MIN

/* Rectangles are half open: x1 <= x < x2, y1 <= y < y2. */
typedef struct OfxRectI {
  int x1, y1, x2, y2;
} OfxRectI;

typedef struct OfxRectD {
  double x1, y1, x2, y2;
} OfxRectD;

/* Component depths. */
#define kOfxBitDepthNone "OfxBitDepthNone"
#define kOfxBitDepthByte "OfxBitDepthByte"
#define kOfxBitDepthShort "OfxBitDepthShort"
#define kOfxBitDepthHalf "OfxBitDepthHalf"
#define kOfxBitDepthFloat "OfxBitDepthFloat"

/* Status codes shared by all APIs (1 to 999). */
#define kOfxStatOK 0
#define kOfxStatFailed ((int)1)
#define kOfxStatErrFatal ((int)2)
#define kOfxStatErrUnknown ((int)3)
#define kOfxStatErrMissingHostFeature ((int)4)
#define kOfxStatErrUnsupported ((int)5)
#define kOfxStatErrExists ((int)6)
#define kOfxStatErrFormat ((int)7)
#define kOfxStatErrMemory ((int)8)
#define kOfxStatErrBadHandle ((int)9)
#define kOfxStatErrBadIndex ((int)10)
#define kOfxStatErrValue ((int)11)
#define kOfxStatReplyYes ((int)12)
#define kOfxStatReplyNo ((int)13)
#define kOfxStatReplyDefault ((int)14)

#ifdef __cplusplus
}
#endif

#endif
