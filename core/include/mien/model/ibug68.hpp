// The iBUG 68-point markup (300-W / Multi-PIE), 0-based: which points are which, and the
// paper's 66-point markup (the 68 without the inner mouth corners). One place for the
// numbers the fitter, the flow, the overlays and the benches index by.
#pragma once

namespace mien::ibug68 {

struct Range {
  int first, last;  // inclusive
  constexpr bool contains(int k) const { return k >= first && k <= last; }
  constexpr int size() const { return last - first + 1; }
};

constexpr int kPointCount = 68;
constexpr int kPaperPointCount = 66;

constexpr Range kJaw{0, 16};        // the contour: matched to the silhouette (§3.1.2)
constexpr Range kJawRight{0, 7};    // the subject's right side of the jaw (x < 0 in the model)
constexpr int kChin = 8;            // on both sides' chains: matched to neither
constexpr Range kJawLeft{9, 16};
constexpr Range kBrows{17, 26};
constexpr Range kNose{27, 35};
constexpr Range kEyes{36, 47};
constexpr Range kMouth{48, 67};      // outer lip 48-59, inner lip 60-67
constexpr Range kInnerLip{60, 67};
constexpr int kInnerMouthCorners[2] = {60, 64};  // absent from the 66-point markup

// Where point k of the 68 sits in a track of `point_count` (68 or 66) points; -1 when the
// 66-point markup lacks it.
constexpr int track_index(int k, int point_count) {
  if (point_count == kPointCount) return k;
  if (k == kInnerMouthCorners[0] || k == kInnerMouthCorners[1]) return -1;
  return k < kInnerMouthCorners[0] ? k : k < kInnerMouthCorners[1] ? k - 1 : k - 2;
}

// The 68-point number of entry i of a track of `point_count` points (the inverse).
constexpr int point_of(int i, int point_count) {
  if (point_count == kPointCount) return i;
  return i < kInnerMouthCorners[0] ? i : i < kInnerMouthCorners[1] - 1 ? i + 1 : i + 2;
}

// Consecutive points joined into the face's outline in overlays (jaw, brows, nose bridge,
// lower nose, eyes and lips closed).
struct Polyline {
  Range range;
  bool closed;
};
constexpr Polyline kOutlines[] = {{kJaw, false},        {{17, 21}, false}, {{22, 26}, false},
                                  {{27, 30}, false},    {{31, 35}, false}, {{36, 41}, true},
                                  {{42, 47}, true},     {{48, 59}, true},  {{60, 67}, true}};

static_assert(track_index(59, 66) == 59 && track_index(61, 66) == 60 && track_index(65, 66) == 63 &&
              track_index(67, 66) == 65);
static_assert(point_of(60, 66) == 61 && point_of(63, 66) == 65 && point_of(65, 66) == 67);

}  // namespace mien::ibug68
