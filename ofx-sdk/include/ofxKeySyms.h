/* OpenFX key symbols: the properties an interact's key actions carry. Only the two property
 * names are declared here; the kOfxKey_* symbol values are not (Mien draws no interacts).
 * Both strings keep their leading 'k', as the specification writes them.
 * Written for Mien from the public OpenFX 1.4 specification (see ofxCore.h). */
#ifndef MIEN_OFX_SDK_OFXKEYSYMS_H
#define MIEN_OFX_SDK_OFXKEYSYMS_H

#define kOfxPropKeySym "kOfxPropKeySym"
#define kOfxPropKeyString "kOfxPropKeyString"

#endif
