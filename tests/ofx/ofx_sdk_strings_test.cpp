// Every string macro of ofx-sdk/ against the string the OpenFX 1.4 specification gives it.
// The table is literal text: its rows were first listed from the headers' #define lines,
// then each expected string checked against the public specification's headers. A later
// edit that changes a header's string, or a typo, fails here. Most strings are the macro's name without its leading 'k'; the
// exceptions the specification makes are tested again by name below, because a header
// "corrected" to the rule would break every host.
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>

#include "ofxCore.h"
#include "ofxImageEffect.h"
#include "ofxInteract.h"
#include "ofxKeySyms.h"
#include "ofxMemory.h"
#include "ofxMessage.h"
#include "ofxMultiThread.h"
#include "ofxParam.h"
#include "ofxProgress.h"
#include "ofxProperty.h"
#include "ofxTimeLine.h"

namespace {

struct MacroString {
  const char* name;
  const char* value;     // what the header defines
  const char* expected;  // what the specification says
};

const MacroString kStrings[] = {
    // ofxCore.h
    {"kOfxActionLoad", kOfxActionLoad, "OfxActionLoad"},
    {"kOfxActionDescribe", kOfxActionDescribe, "OfxActionDescribe"},
    {"kOfxActionUnload", kOfxActionUnload, "OfxActionUnload"},
    {"kOfxActionPurgeCaches", kOfxActionPurgeCaches, "OfxActionPurgeCaches"},
    {"kOfxActionSyncPrivateData", kOfxActionSyncPrivateData, "OfxActionSyncPrivateData"},
    {"kOfxActionCreateInstance", kOfxActionCreateInstance, "OfxActionCreateInstance"},
    {"kOfxActionDestroyInstance", kOfxActionDestroyInstance, "OfxActionDestroyInstance"},
    {"kOfxActionInstanceChanged", kOfxActionInstanceChanged, "OfxActionInstanceChanged"},
    {"kOfxActionBeginInstanceChanged", kOfxActionBeginInstanceChanged, "OfxActionBeginInstanceChanged"},
    {"kOfxActionEndInstanceChanged", kOfxActionEndInstanceChanged, "OfxActionEndInstanceChanged"},
    {"kOfxActionBeginInstanceEdit", kOfxActionBeginInstanceEdit, "OfxActionBeginInstanceEdit"},
    {"kOfxActionEndInstanceEdit", kOfxActionEndInstanceEdit, "OfxActionEndInstanceEdit"},
    {"kOfxPropAPIVersion", kOfxPropAPIVersion, "OfxPropAPIVersion"},
    {"kOfxPropTime", kOfxPropTime, "OfxPropTime"},
    {"kOfxPropIsInteractive", kOfxPropIsInteractive, "OfxPropIsInteractive"},
    {"kOfxPluginPropFilePath", kOfxPluginPropFilePath, "OfxPluginPropFilePath"},
    {"kOfxPropInstanceData", kOfxPropInstanceData, "OfxPropInstanceData"},
    {"kOfxPropType", kOfxPropType, "OfxPropType"},
    {"kOfxPropName", kOfxPropName, "OfxPropName"},
    {"kOfxPropVersion", kOfxPropVersion, "OfxPropVersion"},
    {"kOfxPropVersionLabel", kOfxPropVersionLabel, "OfxPropVersionLabel"},
    {"kOfxPropPluginDescription", kOfxPropPluginDescription, "OfxPropPluginDescription"},
    {"kOfxPropLabel", kOfxPropLabel, "OfxPropLabel"},
    {"kOfxPropIcon", kOfxPropIcon, "OfxPropIcon"},
    {"kOfxPropShortLabel", kOfxPropShortLabel, "OfxPropShortLabel"},
    {"kOfxPropLongLabel", kOfxPropLongLabel, "OfxPropLongLabel"},
    {"kOfxPropChangeReason", kOfxPropChangeReason, "OfxPropChangeReason"},
    {"kOfxPropEffectInstance", kOfxPropEffectInstance, "OfxPropEffectInstance"},
    {"kOfxPropHostOSHandle", kOfxPropHostOSHandle, "OfxPropHostOSHandle"},
    {"kOfxChangeUserEdited", kOfxChangeUserEdited, "OfxChangeUserEdited"},
    {"kOfxChangePluginEdited", kOfxChangePluginEdited, "OfxChangePluginEdited"},
    {"kOfxChangeTime", kOfxChangeTime, "OfxChangeTime"},
    {"kOfxBitDepthNone", kOfxBitDepthNone, "OfxBitDepthNone"},
    {"kOfxBitDepthByte", kOfxBitDepthByte, "OfxBitDepthByte"},
    {"kOfxBitDepthShort", kOfxBitDepthShort, "OfxBitDepthShort"},
    {"kOfxBitDepthHalf", kOfxBitDepthHalf, "OfxBitDepthHalf"},
    {"kOfxBitDepthFloat", kOfxBitDepthFloat, "OfxBitDepthFloat"},
    // ofxProperty.h
    {"kOfxPropertySuite", kOfxPropertySuite, "OfxPropertySuite"},
    // ofxMemory.h
    {"kOfxMemorySuite", kOfxMemorySuite, "OfxMemorySuite"},
    // ofxMultiThread.h
    {"kOfxMultiThreadSuite", kOfxMultiThreadSuite, "OfxMultiThreadSuite"},
    // ofxMessage.h
    {"kOfxMessageSuite", kOfxMessageSuite, "OfxMessageSuite"},
    {"kOfxMessageFatal", kOfxMessageFatal, "OfxMessageFatal"},
    {"kOfxMessageError", kOfxMessageError, "OfxMessageError"},
    {"kOfxMessageWarning", kOfxMessageWarning, "OfxMessageWarning"},
    {"kOfxMessageMessage", kOfxMessageMessage, "OfxMessageMessage"},
    {"kOfxMessageLog", kOfxMessageLog, "OfxMessageLog"},
    {"kOfxMessageQuestion", kOfxMessageQuestion, "OfxMessageQuestion"},
    // ofxProgress.h
    {"kOfxProgressSuite", kOfxProgressSuite, "OfxProgressSuite"},
    // ofxTimeLine.h
    {"kOfxTimeLineSuite", kOfxTimeLineSuite, "OfxTimeLineSuite"},
    // ofxInteract.h
    {"kOfxInteractSuite", kOfxInteractSuite, "OfxInteractSuite"},
    {"kOfxInteractActionDraw", kOfxInteractActionDraw, "OfxInteractActionDraw"},
    {"kOfxInteractActionPenMotion", kOfxInteractActionPenMotion, "OfxInteractActionPenMotion"},
    {"kOfxInteractActionPenDown", kOfxInteractActionPenDown, "OfxInteractActionPenDown"},
    {"kOfxInteractActionPenUp", kOfxInteractActionPenUp, "OfxInteractActionPenUp"},
    {"kOfxInteractActionKeyDown", kOfxInteractActionKeyDown, "OfxInteractActionKeyDown"},
    {"kOfxInteractActionKeyUp", kOfxInteractActionKeyUp, "OfxInteractActionKeyUp"},
    {"kOfxInteractActionKeyRepeat", kOfxInteractActionKeyRepeat, "OfxInteractActionKeyRepeat"},
    {"kOfxInteractActionGainFocus", kOfxInteractActionGainFocus, "OfxInteractActionGainFocus"},
    {"kOfxInteractActionLoseFocus", kOfxInteractActionLoseFocus, "OfxInteractActionLoseFocus"},
    {"kOfxInteractPropPixelScale", kOfxInteractPropPixelScale, "OfxInteractPropPixelScale"},
    {"kOfxInteractPropBackgroundColour", kOfxInteractPropBackgroundColour, "OfxInteractPropBackgroundColour"},
    {"kOfxInteractPropViewportSize", kOfxInteractPropViewportSize, "OfxInteractPropViewport"},
    {"kOfxInteractPropPenPosition", kOfxInteractPropPenPosition, "OfxInteractPropPenPosition"},
    {"kOfxInteractPropPenPressure", kOfxInteractPropPenPressure, "OfxInteractPropPenPressure"},
    // ofxKeySyms.h
    {"kOfxPropKeySym", kOfxPropKeySym, "kOfxPropKeySym"},
    {"kOfxPropKeyString", kOfxPropKeyString, "kOfxPropKeyString"},
    // ofxParam.h
    {"kOfxParameterSuite", kOfxParameterSuite, "OfxParameterSuite"},
    {"kOfxTypeParameter", kOfxTypeParameter, "OfxTypeParameter"},
    {"kOfxTypeParameterInstance", kOfxTypeParameterInstance, "OfxTypeParameterInstance"},
    {"kOfxParamTypeInteger", kOfxParamTypeInteger, "OfxParamTypeInteger"},
    {"kOfxParamTypeDouble", kOfxParamTypeDouble, "OfxParamTypeDouble"},
    {"kOfxParamTypeBoolean", kOfxParamTypeBoolean, "OfxParamTypeBoolean"},
    {"kOfxParamTypeChoice", kOfxParamTypeChoice, "OfxParamTypeChoice"},
    {"kOfxParamTypeRGBA", kOfxParamTypeRGBA, "OfxParamTypeRGBA"},
    {"kOfxParamTypeRGB", kOfxParamTypeRGB, "OfxParamTypeRGB"},
    {"kOfxParamTypeDouble2D", kOfxParamTypeDouble2D, "OfxParamTypeDouble2D"},
    {"kOfxParamTypeInteger2D", kOfxParamTypeInteger2D, "OfxParamTypeInteger2D"},
    {"kOfxParamTypeDouble3D", kOfxParamTypeDouble3D, "OfxParamTypeDouble3D"},
    {"kOfxParamTypeInteger3D", kOfxParamTypeInteger3D, "OfxParamTypeInteger3D"},
    {"kOfxParamTypeString", kOfxParamTypeString, "OfxParamTypeString"},
    {"kOfxParamTypeCustom", kOfxParamTypeCustom, "OfxParamTypeCustom"},
    {"kOfxParamTypeGroup", kOfxParamTypeGroup, "OfxParamTypeGroup"},
    {"kOfxParamTypePage", kOfxParamTypePage, "OfxParamTypePage"},
    {"kOfxParamTypePushButton", kOfxParamTypePushButton, "OfxParamTypePushButton"},
    {"kOfxParamHostPropSupportsCustomAnimation", kOfxParamHostPropSupportsCustomAnimation, "OfxParamHostPropSupportsCustomAnimation"},
    {"kOfxParamHostPropSupportsStringAnimation", kOfxParamHostPropSupportsStringAnimation, "OfxParamHostPropSupportsStringAnimation"},
    {"kOfxParamHostPropSupportsBooleanAnimation", kOfxParamHostPropSupportsBooleanAnimation, "OfxParamHostPropSupportsBooleanAnimation"},
    {"kOfxParamHostPropSupportsChoiceAnimation", kOfxParamHostPropSupportsChoiceAnimation, "OfxParamHostPropSupportsChoiceAnimation"},
    {"kOfxParamHostPropSupportsCustomInteract", kOfxParamHostPropSupportsCustomInteract, "OfxParamHostPropSupportsCustomInteract"},
    {"kOfxParamHostPropMaxParameters", kOfxParamHostPropMaxParameters, "OfxParamHostPropMaxParameters"},
    {"kOfxParamHostPropMaxPages", kOfxParamHostPropMaxPages, "OfxParamHostPropMaxPages"},
    {"kOfxParamHostPropPageRowColumnCount", kOfxParamHostPropPageRowColumnCount, "OfxParamHostPropPageRowColumnCount"},
    {"kOfxParamPageSkipRow", kOfxParamPageSkipRow, "OfxParamPageSkipRow"},
    {"kOfxParamPageSkipColumn", kOfxParamPageSkipColumn, "OfxParamPageSkipColumn"},
    {"kOfxParamPropInteractV1", kOfxParamPropInteractV1, "OfxParamPropInteractV1"},
    {"kOfxParamPropInteractSizeAspect", kOfxParamPropInteractSizeAspect, "OfxParamPropInteractSizeAspect"},
    {"kOfxParamPropInteractMinimumSize", kOfxParamPropInteractMinimumSize, "OfxParamPropInteractMinimumSize"},
    {"kOfxParamPropInteractPreferedSize", kOfxParamPropInteractPreferedSize, "OfxParamPropInteractPreferedSize"},
    {"kOfxParamPropType", kOfxParamPropType, "OfxParamPropType"},
    {"kOfxParamPropAnimates", kOfxParamPropAnimates, "OfxParamPropAnimates"},
    {"kOfxParamPropCanUndo", kOfxParamPropCanUndo, "OfxParamPropCanUndo"},
    {"kOfxParamPropIsAnimating", kOfxParamPropIsAnimating, "OfxParamPropIsAnimating"},
    {"kOfxParamPropPluginMayWrite", kOfxParamPropPluginMayWrite, "OfxParamPropPluginMayWrite"},
    {"kOfxParamPropPersistant", kOfxParamPropPersistant, "OfxParamPropPersistant"},
    {"kOfxParamPropEvaluateOnChange", kOfxParamPropEvaluateOnChange, "OfxParamPropEvaluateOnChange"},
    {"kOfxParamPropSecret", kOfxParamPropSecret, "OfxParamPropSecret"},
    {"kOfxParamPropScriptName", kOfxParamPropScriptName, "OfxParamPropScriptName"},
    {"kOfxParamPropCacheInvalidation", kOfxParamPropCacheInvalidation, "OfxParamPropCacheInvalidation"},
    {"kOfxParamInvalidateValueChange", kOfxParamInvalidateValueChange, "OfxParamInvalidateValueChange"},
    {"kOfxParamInvalidateValueChangeToEnd", kOfxParamInvalidateValueChangeToEnd, "OfxParamInvalidateValueChangeToEnd"},
    {"kOfxParamInvalidateAll", kOfxParamInvalidateAll, "OfxParamInvalidateAll"},
    {"kOfxParamPropHint", kOfxParamPropHint, "OfxParamPropHint"},
    {"kOfxParamPropDefault", kOfxParamPropDefault, "OfxParamPropDefault"},
    {"kOfxParamPropDoubleType", kOfxParamPropDoubleType, "OfxParamPropDoubleType"},
    {"kOfxParamDoubleTypePlain", kOfxParamDoubleTypePlain, "OfxParamDoubleTypePlain"},
    {"kOfxParamDoubleTypeScale", kOfxParamDoubleTypeScale, "OfxParamDoubleTypeScale"},
    {"kOfxParamDoubleTypeAngle", kOfxParamDoubleTypeAngle, "OfxParamDoubleTypeAngle"},
    {"kOfxParamDoubleTypeTime", kOfxParamDoubleTypeTime, "OfxParamDoubleTypeTime"},
    {"kOfxParamDoubleTypeAbsoluteTime", kOfxParamDoubleTypeAbsoluteTime, "OfxParamDoubleTypeAbsoluteTime"},
    {"kOfxParamDoubleTypeNormalisedX", kOfxParamDoubleTypeNormalisedX, "OfxParamDoubleTypeNormalisedX"},
    {"kOfxParamDoubleTypeNormalisedY", kOfxParamDoubleTypeNormalisedY, "OfxParamDoubleTypeNormalisedY"},
    {"kOfxParamDoubleTypeNormalisedXAbsolute", kOfxParamDoubleTypeNormalisedXAbsolute, "OfxParamDoubleTypeNormalisedXAbsolute"},
    {"kOfxParamDoubleTypeNormalisedYAbsolute", kOfxParamDoubleTypeNormalisedYAbsolute, "OfxParamDoubleTypeNormalisedYAbsolute"},
    {"kOfxParamDoubleTypeNormalisedXY", kOfxParamDoubleTypeNormalisedXY, "OfxParamDoubleTypeNormalisedXY"},
    {"kOfxParamDoubleTypeNormalisedXYAbsolute", kOfxParamDoubleTypeNormalisedXYAbsolute, "OfxParamDoubleTypeNormalisedXYAbsolute"},
    {"kOfxParamPropShowTimeMarker", kOfxParamPropShowTimeMarker, "OfxParamPropShowTimeMarker"},
    {"kOfxPluginPropParamPageOrder", kOfxPluginPropParamPageOrder, "OfxPluginPropParamPageOrder"},
    {"kOfxParamPropPageChild", kOfxParamPropPageChild, "OfxParamPropPageChild"},
    {"kOfxParamPropParent", kOfxParamPropParent, "OfxParamPropParent"},
    {"kOfxParamPropEnabled", kOfxParamPropEnabled, "OfxParamPropEnabled"},
    {"kOfxParamPropDataPtr", kOfxParamPropDataPtr, "OfxParamPropDataPtr"},
    {"kOfxParamPropChoiceOption", kOfxParamPropChoiceOption, "OfxParamPropChoiceOption"},
    {"kOfxParamPropMin", kOfxParamPropMin, "OfxParamPropMin"},
    {"kOfxParamPropMax", kOfxParamPropMax, "OfxParamPropMax"},
    {"kOfxParamPropDisplayMin", kOfxParamPropDisplayMin, "OfxParamPropDisplayMin"},
    {"kOfxParamPropDisplayMax", kOfxParamPropDisplayMax, "OfxParamPropDisplayMax"},
    {"kOfxParamPropIncrement", kOfxParamPropIncrement, "OfxParamPropIncrement"},
    {"kOfxParamPropDigits", kOfxParamPropDigits, "OfxParamPropDigits"},
    {"kOfxParamPropDimensionLabel", kOfxParamPropDimensionLabel, "OfxParamPropDimensionLabel"},
    {"kOfxParamPropIsAutoKeying", kOfxParamPropIsAutoKeying, "OfxParamPropIsAutoKeying"},
    {"kOfxParamPropCustomInterpCallbackV1", kOfxParamPropCustomInterpCallbackV1, "OfxParamPropCustomCallbackV1"},
    {"kOfxParamPropStringMode", kOfxParamPropStringMode, "OfxParamPropStringMode"},
    {"kOfxParamPropStringFilePathExists", kOfxParamPropStringFilePathExists, "OfxParamPropStringFilePathExists"},
    {"kOfxParamStringIsSingleLine", kOfxParamStringIsSingleLine, "OfxParamStringIsSingleLine"},
    {"kOfxParamStringIsMultiLine", kOfxParamStringIsMultiLine, "OfxParamStringIsMultiLine"},
    {"kOfxParamStringIsFilePath", kOfxParamStringIsFilePath, "OfxParamStringIsFilePath"},
    {"kOfxParamStringIsDirectoryPath", kOfxParamStringIsDirectoryPath, "OfxParamStringIsDirectoryPath"},
    {"kOfxParamStringIsLabel", kOfxParamStringIsLabel, "OfxParamStringIsLabel"},
    {"kOfxParamPropCustomValue", kOfxParamPropCustomValue, "OfxParamPropCustomValue"},
    {"kOfxParamPropInterpolationTime", kOfxParamPropInterpolationTime, "OfxParamPropInterpolationTime"},
    {"kOfxParamPropInterpolationAmount", kOfxParamPropInterpolationAmount, "OfxParamPropInterpolationAmount"},
    // ofxImageEffect.h
    {"kOfxImageEffectPluginApi", kOfxImageEffectPluginApi, "OfxImageEffectPluginAPI"},
    {"kOfxImageComponentNone", kOfxImageComponentNone, "OfxImageComponentNone"},
    {"kOfxImageComponentRGBA", kOfxImageComponentRGBA, "OfxImageComponentRGBA"},
    {"kOfxImageComponentRGB", kOfxImageComponentRGB, "OfxImageComponentRGB"},
    {"kOfxImageComponentAlpha", kOfxImageComponentAlpha, "OfxImageComponentAlpha"},
    {"kOfxImageComponentYUVA", kOfxImageComponentYUVA, "OfxImageComponentYUVA"},
    {"kOfxImageEffectContextGenerator", kOfxImageEffectContextGenerator, "OfxImageEffectContextGenerator"},
    {"kOfxImageEffectContextFilter", kOfxImageEffectContextFilter, "OfxImageEffectContextFilter"},
    {"kOfxImageEffectContextTransition", kOfxImageEffectContextTransition, "OfxImageEffectContextTransition"},
    {"kOfxImageEffectContextPaint", kOfxImageEffectContextPaint, "OfxImageEffectContextPaint"},
    {"kOfxImageEffectContextGeneral", kOfxImageEffectContextGeneral, "OfxImageEffectContextGeneral"},
    {"kOfxImageEffectContextRetimer", kOfxImageEffectContextRetimer, "OfxImageEffectContextRetimer"},
    {"kOfxTypeImageEffectHost", kOfxTypeImageEffectHost, "OfxTypeImageEffectHost"},
    {"kOfxTypeImageEffect", kOfxTypeImageEffect, "OfxTypeImageEffect"},
    {"kOfxTypeImageEffectInstance", kOfxTypeImageEffectInstance, "OfxTypeImageEffectInstance"},
    {"kOfxTypeClip", kOfxTypeClip, "OfxTypeClip"},
    {"kOfxTypeImage", kOfxTypeImage, "OfxTypeImage"},
    {"kOfxImageEffectActionGetRegionOfDefinition", kOfxImageEffectActionGetRegionOfDefinition, "OfxImageEffectActionGetRegionOfDefinition"},
    {"kOfxImageEffectActionGetRegionsOfInterest", kOfxImageEffectActionGetRegionsOfInterest, "OfxImageEffectActionGetRegionsOfInterest"},
    {"kOfxImageEffectActionGetTimeDomain", kOfxImageEffectActionGetTimeDomain, "OfxImageEffectActionGetTimeDomain"},
    {"kOfxImageEffectActionGetFramesNeeded", kOfxImageEffectActionGetFramesNeeded, "OfxImageEffectActionGetFramesNeeded"},
    {"kOfxImageEffectActionGetClipPreferences", kOfxImageEffectActionGetClipPreferences, "OfxImageEffectActionGetClipPreferences"},
    {"kOfxImageEffectActionIsIdentity", kOfxImageEffectActionIsIdentity, "OfxImageEffectActionIsIdentity"},
    {"kOfxImageEffectActionRender", kOfxImageEffectActionRender, "OfxImageEffectActionRender"},
    {"kOfxImageEffectActionBeginSequenceRender", kOfxImageEffectActionBeginSequenceRender, "OfxImageEffectActionBeginSequenceRender"},
    {"kOfxImageEffectActionEndSequenceRender", kOfxImageEffectActionEndSequenceRender, "OfxImageEffectActionEndSequenceRender"},
    {"kOfxImageEffectActionDescribeInContext", kOfxImageEffectActionDescribeInContext, "OfxImageEffectActionDescribeInContext"},
    {"kOfxImageEffectPropSupportedContexts", kOfxImageEffectPropSupportedContexts, "OfxImageEffectPropSupportedContexts"},
    {"kOfxImageEffectPropPluginHandle", kOfxImageEffectPropPluginHandle, "OfxImageEffectPropPluginHandle"},
    {"kOfxImageEffectHostPropIsBackground", kOfxImageEffectHostPropIsBackground, "OfxImageEffectHostPropIsBackground"},
    {"kOfxImageEffectPluginPropSingleInstance", kOfxImageEffectPluginPropSingleInstance, "OfxImageEffectPluginPropSingleInstance"},
    {"kOfxImageEffectPluginRenderThreadSafety", kOfxImageEffectPluginRenderThreadSafety, "OfxImageEffectPluginRenderThreadSafety"},
    {"kOfxImageEffectRenderUnsafe", kOfxImageEffectRenderUnsafe, "OfxImageEffectRenderUnsafe"},
    {"kOfxImageEffectRenderInstanceSafe", kOfxImageEffectRenderInstanceSafe, "OfxImageEffectRenderInstanceSafe"},
    {"kOfxImageEffectRenderFullySafe", kOfxImageEffectRenderFullySafe, "OfxImageEffectRenderFullySafe"},
    {"kOfxImageEffectPluginPropHostFrameThreading", kOfxImageEffectPluginPropHostFrameThreading, "OfxImageEffectPluginPropHostFrameThreading"},
    {"kOfxImageEffectPropSupportsMultipleClipDepths", kOfxImageEffectPropSupportsMultipleClipDepths, "OfxImageEffectPropMultipleClipDepths"},
    {"kOfxImageEffectPropSupportsMultipleClipPARs", kOfxImageEffectPropSupportsMultipleClipPARs, "OfxImageEffectPropSupportsMultipleClipPARs"},
    {"kOfxImageEffectPropClipPreferencesSlaveParam", kOfxImageEffectPropClipPreferencesSlaveParam, "OfxImageEffectPropClipPreferencesSlaveParam"},
    {"kOfxImageEffectPropSetableFrameRate", kOfxImageEffectPropSetableFrameRate, "OfxImageEffectPropSetableFrameRate"},
    {"kOfxImageEffectPropSetableFielding", kOfxImageEffectPropSetableFielding, "OfxImageEffectPropSetableFielding"},
    {"kOfxImageEffectInstancePropSequentialRender", kOfxImageEffectInstancePropSequentialRender, "OfxImageEffectInstancePropSequentialRender"},
    {"kOfxImageEffectPropSequentialRenderStatus", kOfxImageEffectPropSequentialRenderStatus, "OfxImageEffectPropSequentialRenderStatus"},
    {"kOfxImageEffectHostPropNativeOrigin", kOfxImageEffectHostPropNativeOrigin, "OfxImageEffectHostPropNativeOrigin"},
    {"kOfxHostNativeOriginBottomLeft", kOfxHostNativeOriginBottomLeft, "kOfxImageEffectHostPropNativeOriginBottomLeft"},
    {"kOfxHostNativeOriginTopLeft", kOfxHostNativeOriginTopLeft, "kOfxImageEffectHostPropNativeOriginTopLeft"},
    {"kOfxHostNativeOriginCenter", kOfxHostNativeOriginCenter, "kOfxImageEffectHostPropNativeOriginCenter"},
    {"kOfxImageEffectPropInteractiveRenderStatus", kOfxImageEffectPropInteractiveRenderStatus, "OfxImageEffectPropInteractiveRenderStatus"},
    {"kOfxImageEffectPluginPropGrouping", kOfxImageEffectPluginPropGrouping, "OfxImageEffectPluginPropGrouping"},
    {"kOfxImageEffectPropSupportsOverlays", kOfxImageEffectPropSupportsOverlays, "OfxImageEffectPropSupportsOverlays"},
    {"kOfxImageEffectPluginPropOverlayInteractV1", kOfxImageEffectPluginPropOverlayInteractV1, "OfxImageEffectPluginPropOverlayInteractV1"},
    {"kOfxImageEffectPropSupportsMultiResolution", kOfxImageEffectPropSupportsMultiResolution, "OfxImageEffectPropSupportsMultiResolution"},
    {"kOfxImageEffectPropSupportsTiles", kOfxImageEffectPropSupportsTiles, "OfxImageEffectPropSupportsTiles"},
    {"kOfxImageEffectPropTemporalClipAccess", kOfxImageEffectPropTemporalClipAccess, "OfxImageEffectPropTemporalClipAccess"},
    {"kOfxImageEffectPropContext", kOfxImageEffectPropContext, "OfxImageEffectPropContext"},
    {"kOfxImageEffectPropPixelDepth", kOfxImageEffectPropPixelDepth, "OfxImageEffectPropPixelDepth"},
    {"kOfxImageEffectPropComponents", kOfxImageEffectPropComponents, "OfxImageEffectPropComponents"},
    {"kOfxImagePropUniqueIdentifier", kOfxImagePropUniqueIdentifier, "OfxImagePropUniqueIdentifier"},
    {"kOfxImageClipPropContinuousSamples", kOfxImageClipPropContinuousSamples, "OfxImageClipPropContinuousSamples"},
    {"kOfxImageClipPropUnmappedPixelDepth", kOfxImageClipPropUnmappedPixelDepth, "OfxImageClipPropUnmappedPixelDepth"},
    {"kOfxImageClipPropUnmappedComponents", kOfxImageClipPropUnmappedComponents, "OfxImageClipPropUnmappedComponents"},
    {"kOfxImageEffectPropPreMultiplication", kOfxImageEffectPropPreMultiplication, "OfxImageEffectPropPreMultiplication"},
    {"kOfxImageOpaque", kOfxImageOpaque, "OfxImageOpaque"},
    {"kOfxImagePreMultiplied", kOfxImagePreMultiplied, "OfxImageAlphaPremultiplied"},
    {"kOfxImageUnPreMultiplied", kOfxImageUnPreMultiplied, "OfxImageAlphaUnPremultiplied"},
    {"kOfxImageEffectPropSupportedPixelDepths", kOfxImageEffectPropSupportedPixelDepths, "OfxImageEffectPropSupportedPixelDepths"},
    {"kOfxImageEffectPropSupportedComponents", kOfxImageEffectPropSupportedComponents, "OfxImageEffectPropSupportedComponents"},
    {"kOfxImageClipPropOptional", kOfxImageClipPropOptional, "OfxImageClipPropOptional"},
    {"kOfxImageClipPropIsMask", kOfxImageClipPropIsMask, "OfxImageClipPropIsMask"},
    {"kOfxImagePropPixelAspectRatio", kOfxImagePropPixelAspectRatio, "OfxImagePropPixelAspectRatio"},
    {"kOfxImageEffectPropFrameRate", kOfxImageEffectPropFrameRate, "OfxImageEffectPropFrameRate"},
    {"kOfxImageEffectPropUnmappedFrameRate", kOfxImageEffectPropUnmappedFrameRate, "OfxImageEffectPropUnmappedFrameRate"},
    {"kOfxImageEffectPropFrameStep", kOfxImageEffectPropFrameStep, "OfxImageEffectPropFrameStep"},
    {"kOfxImageEffectPropFrameRange", kOfxImageEffectPropFrameRange, "OfxImageEffectPropFrameRange"},
    {"kOfxImageEffectPropUnmappedFrameRange", kOfxImageEffectPropUnmappedFrameRange, "OfxImageEffectPropUnmappedFrameRange"},
    {"kOfxImageClipPropConnected", kOfxImageClipPropConnected, "OfxImageClipPropConnected"},
    {"kOfxImageEffectFrameVarying", kOfxImageEffectFrameVarying, "OfxImageEffectFrameVarying"},
    {"kOfxImageEffectPropRenderScale", kOfxImageEffectPropRenderScale, "OfxImageEffectPropRenderScale"},
    {"kOfxImageEffectPropProjectExtent", kOfxImageEffectPropProjectExtent, "OfxImageEffectPropProjectExtent"},
    {"kOfxImageEffectPropProjectSize", kOfxImageEffectPropProjectSize, "OfxImageEffectPropProjectSize"},
    {"kOfxImageEffectPropProjectOffset", kOfxImageEffectPropProjectOffset, "OfxImageEffectPropProjectOffset"},
    {"kOfxImageEffectPropProjectPixelAspectRatio", kOfxImageEffectPropProjectPixelAspectRatio, "OfxImageEffectPropPixelAspectRatio"},
    {"kOfxImageEffectInstancePropEffectDuration", kOfxImageEffectInstancePropEffectDuration, "OfxImageEffectInstancePropEffectDuration"},
    {"kOfxImageClipPropFieldOrder", kOfxImageClipPropFieldOrder, "OfxImageClipPropFieldOrder"},
    {"kOfxImagePropData", kOfxImagePropData, "OfxImagePropData"},
    {"kOfxImagePropBounds", kOfxImagePropBounds, "OfxImagePropBounds"},
    {"kOfxImagePropRegionOfDefinition", kOfxImagePropRegionOfDefinition, "OfxImagePropRegionOfDefinition"},
    {"kOfxImagePropRowBytes", kOfxImagePropRowBytes, "OfxImagePropRowBytes"},
    {"kOfxImagePropField", kOfxImagePropField, "OfxImagePropField"},
    {"kOfxImageEffectPluginPropFieldRenderTwiceAlways", kOfxImageEffectPluginPropFieldRenderTwiceAlways, "OfxImageEffectPluginPropFieldRenderTwiceAlways"},
    {"kOfxImageClipPropFieldExtraction", kOfxImageClipPropFieldExtraction, "OfxImageClipPropFieldExtraction"},
    {"kOfxImageEffectPropFieldToRender", kOfxImageEffectPropFieldToRender, "OfxImageEffectPropFieldToRender"},
    {"kOfxImageEffectPropRegionOfDefinition", kOfxImageEffectPropRegionOfDefinition, "OfxImageEffectPropRegionOfDefinition"},
    {"kOfxImageEffectPropRegionOfInterest", kOfxImageEffectPropRegionOfInterest, "OfxImageEffectPropRegionOfInterest"},
    {"kOfxImageEffectPropRenderWindow", kOfxImageEffectPropRenderWindow, "OfxImageEffectPropRenderWindow"},
    {"kOfxImageFieldNone", kOfxImageFieldNone, "OfxFieldNone"},
    {"kOfxImageFieldLower", kOfxImageFieldLower, "OfxFieldLower"},
    {"kOfxImageFieldUpper", kOfxImageFieldUpper, "OfxFieldUpper"},
    {"kOfxImageFieldBoth", kOfxImageFieldBoth, "OfxFieldBoth"},
    {"kOfxImageFieldSingle", kOfxImageFieldSingle, "OfxFieldSingle"},
    {"kOfxImageFieldDoubled", kOfxImageFieldDoubled, "OfxFieldDoubled"},
    {"kOfxImageEffectOutputClipName", kOfxImageEffectOutputClipName, "Output"},
    {"kOfxImageEffectSimpleSourceClipName", kOfxImageEffectSimpleSourceClipName, "Source"},
    {"kOfxImageEffectTransitionSourceFromClipName", kOfxImageEffectTransitionSourceFromClipName, "SourceFrom"},
    {"kOfxImageEffectTransitionSourceToClipName", kOfxImageEffectTransitionSourceToClipName, "SourceTo"},
    {"kOfxImageEffectTransitionParamName", kOfxImageEffectTransitionParamName, "Transition"},
    {"kOfxImageEffectRetimerParamName", kOfxImageEffectRetimerParamName, "SourceTime"},
    {"kOfxImageEffectSuite", kOfxImageEffectSuite, "OfxImageEffectSuite"},
};

TEST(OfxSdkStrings, EveryMacroHasTheSpecifiedString) {
  for (const auto& row : kStrings) EXPECT_STREQ(row.value, row.expected) << row.name;
}

TEST(OfxSdkStrings, TableCoversEveryStringMacroOnce) {
  std::set<std::string> names;
  for (const auto& row : kStrings) EXPECT_TRUE(names.insert(row.name).second) << row.name;
  EXPECT_EQ(names.size(), 259u);
}

// The macros whose string is not their name without the 'k'.
TEST(OfxSdkStrings, TheSpecificationsExceptions) {
  EXPECT_STREQ(kOfxImageEffectPropSupportsMultipleClipDepths, "OfxImageEffectPropMultipleClipDepths");
  EXPECT_STREQ(kOfxImagePreMultiplied, "OfxImageAlphaPremultiplied");
  EXPECT_STREQ(kOfxImageUnPreMultiplied, "OfxImageAlphaUnPremultiplied");
  EXPECT_STREQ(kOfxImageEffectPropProjectPixelAspectRatio, "OfxImageEffectPropPixelAspectRatio");
  EXPECT_STREQ(kOfxImageEffectPluginApi, "OfxImageEffectPluginAPI");
  EXPECT_STREQ(kOfxImageFieldNone, "OfxFieldNone");
  EXPECT_STREQ(kOfxInteractPropViewportSize, "OfxInteractPropViewport");
  EXPECT_STREQ(kOfxParamPropCustomInterpCallbackV1, "OfxParamPropCustomCallbackV1");
  EXPECT_STREQ(kOfxHostNativeOriginBottomLeft, "kOfxImageEffectHostPropNativeOriginBottomLeft");
  EXPECT_STREQ(kOfxImageEffectOutputClipName, "Output");
  EXPECT_STREQ(kOfxImageEffectSimpleSourceClipName, "Source");
  EXPECT_STREQ(kOfxPropKeySym, "kOfxPropKeySym");  // a review found these once invented
  EXPECT_STREQ(kOfxPropKeyString, "kOfxPropKeyString");
}

struct MacroNumber {
  const char* name;
  long value;
  long expected;
};

const MacroNumber kNumbers[] = {
    {"kOfxStatOK", kOfxStatOK, 0},
    {"kOfxStatFailed", kOfxStatFailed, 1},
    {"kOfxStatErrFatal", kOfxStatErrFatal, 2},
    {"kOfxStatErrUnknown", kOfxStatErrUnknown, 3},
    {"kOfxStatErrMissingHostFeature", kOfxStatErrMissingHostFeature, 4},
    {"kOfxStatErrUnsupported", kOfxStatErrUnsupported, 5},
    {"kOfxStatErrExists", kOfxStatErrExists, 6},
    {"kOfxStatErrFormat", kOfxStatErrFormat, 7},
    {"kOfxStatErrMemory", kOfxStatErrMemory, 8},
    {"kOfxStatErrBadHandle", kOfxStatErrBadHandle, 9},
    {"kOfxStatErrBadIndex", kOfxStatErrBadIndex, 10},
    {"kOfxStatErrValue", kOfxStatErrValue, 11},
    {"kOfxStatReplyYes", kOfxStatReplyYes, 12},
    {"kOfxStatReplyNo", kOfxStatReplyNo, 13},
    {"kOfxStatReplyDefault", kOfxStatReplyDefault, 14},
    {"kOfxStatErrImageFormat", kOfxStatErrImageFormat, 1000},
    {"kOfxImageEffectPluginApiVersion", kOfxImageEffectPluginApiVersion, 1},
    {"kOfxFlagInfiniteMax", kOfxFlagInfiniteMax, 2147483647L},
    {"kOfxFlagInfiniteMin", kOfxFlagInfiniteMin, -2147483647L - 1},
};

TEST(OfxSdkStrings, StatusCodesAndNumbers) {
  for (const auto& row : kNumbers) EXPECT_EQ(row.value, row.expected) << row.name;
}

}  // namespace
