/* OpenFX pixel structs: one per component layout and depth, components in memory order.
 * Written for Mien from the public OpenFX 1.4 specification (see ofxCore.h). */
#ifndef MIEN_OFX_SDK_OFXPIXELS_H
#define MIEN_OFX_SDK_OFXPIXELS_H

#ifdef __cplusplus
extern "C" {
#endif

typedef struct OfxRGBAColourB {
  unsigned char r, g, b, a;
} OfxRGBAColourB;

typedef struct OfxRGBAColourS {
  unsigned short r, g, b, a;
} OfxRGBAColourS;

typedef struct OfxRGBAColourF {
  float r, g, b, a;
} OfxRGBAColourF;

typedef struct OfxRGBAColourD {
  double r, g, b, a;
} OfxRGBAColourD;

typedef struct OfxRGBColourB {
  unsigned char r, g, b;
} OfxRGBColourB;

typedef struct OfxRGBColourS {
  unsigned short r, g, b;
} OfxRGBColourS;

typedef struct OfxRGBColourF {
  float r, g, b;
} OfxRGBColourF;

typedef struct OfxRGBColourD {
  double r, g, b;
} OfxRGBColourD;

typedef struct OfxYUVAColourB {
  unsigned char y, u, v, a;
} OfxYUVAColourB;

typedef struct OfxYUVAColourS {
  unsigned short y, u, v, a;
} OfxYUVAColourS;

typedef struct OfxYUVAColourF {
  float y, u, v, a;
} OfxYUVAColourF;

#ifdef __cplusplus
}
#endif

#endif
