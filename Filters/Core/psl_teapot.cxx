// psl_teapot.cxx: tessellation of the Utah (Newell) teapot. See psl_teapot.h.
#include "psl_teapot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace psl {
namespace {

// ---------------------------------------------------------------------------------------------
// The classic public-domain Newell teapot data: 32 patches of 16 control point indices (1-based,
// as in the data set), row-major 4 x 4.
// ---------------------------------------------------------------------------------------------
const int NewellPatches[TeapotNumberOfPatches][16] = {
  // rim
  { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16 },
  { 4, 17, 18, 19, 8, 20, 21, 22, 12, 23, 24, 25, 16, 26, 27, 28 },
  { 19, 29, 30, 31, 22, 32, 33, 34, 25, 35, 36, 37, 28, 38, 39, 40 },
  { 31, 41, 42, 1, 34, 43, 44, 5, 37, 45, 46, 9, 40, 47, 48, 13 },
  // body, upper
  { 13, 14, 15, 16, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60 },
  { 16, 26, 27, 28, 52, 61, 62, 63, 56, 64, 65, 66, 60, 67, 68, 69 },
  { 28, 38, 39, 40, 63, 70, 71, 72, 66, 73, 74, 75, 69, 76, 77, 78 },
  { 40, 47, 48, 13, 72, 79, 80, 49, 75, 81, 82, 53, 78, 83, 84, 57 },
  // body, lower
  { 57, 58, 59, 60, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96 },
  { 60, 67, 68, 69, 88, 97, 98, 99, 92, 100, 101, 102, 96, 103, 104, 105 },
  { 69, 76, 77, 78, 99, 106, 107, 108, 102, 109, 110, 111, 105, 112, 113, 114 },
  { 78, 83, 84, 57, 108, 115, 116, 85, 111, 117, 118, 89, 114, 119, 120, 93 },
  // handle
  { 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136 },
  { 124, 137, 138, 121, 128, 139, 140, 125, 132, 141, 142, 129, 136, 143, 144, 133 },
  { 133, 134, 135, 136, 145, 146, 147, 148, 149, 150, 151, 152, 69, 153, 154, 155 },
  { 136, 143, 144, 133, 148, 156, 157, 145, 152, 158, 159, 149, 155, 160, 161, 69 },
  // spout
  { 162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176, 177 },
  { 165, 178, 179, 162, 169, 180, 181, 166, 173, 182, 183, 170, 177, 184, 185, 174 },
  { 174, 175, 176, 177, 186, 187, 188, 189, 190, 191, 192, 193, 194, 195, 196, 197 },
  { 177, 184, 185, 174, 189, 198, 199, 186, 193, 200, 201, 190, 197, 202, 203, 194 },
  // lid, knob
  { 204, 204, 204, 204, 207, 208, 209, 210, 211, 211, 211, 211, 212, 213, 214, 215 },
  { 204, 204, 204, 204, 210, 217, 218, 219, 211, 211, 211, 211, 215, 220, 221, 222 },
  { 204, 204, 204, 204, 219, 224, 225, 226, 211, 211, 211, 211, 222, 227, 228, 229 },
  { 204, 204, 204, 204, 226, 230, 231, 207, 211, 211, 211, 211, 229, 232, 233, 212 },
  // lid
  { 212, 213, 214, 215, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245 },
  { 215, 220, 221, 222, 237, 246, 247, 248, 241, 249, 250, 251, 245, 252, 253, 254 },
  { 222, 227, 228, 229, 248, 255, 256, 257, 251, 258, 259, 260, 254, 261, 262, 263 },
  { 229, 232, 233, 212, 257, 264, 265, 234, 260, 266, 267, 238, 263, 268, 269, 242 },
  // bottom
  { 270, 270, 270, 270, 279, 280, 281, 282, 275, 276, 277, 278, 271, 272, 273, 274 },
  { 270, 270, 270, 270, 282, 289, 290, 291, 278, 286, 287, 288, 274, 283, 284, 285 },
  { 270, 270, 270, 270, 291, 298, 299, 300, 288, 295, 296, 297, 285, 292, 293, 294 },
  { 270, 270, 270, 270, 300, 305, 306, 279, 297, 303, 304, 275, 294, 301, 302, 271 },
};

// The 306 control points (x, y, z), +Z up. Points 205, 206, 216 and 223 are part of the data set
// but not referenced by any patch.
const double NewellVertices[TeapotNumberOfControlPoints][3] = {
  { 1.4, 0.0, 2.4 },            // 1
  { 1.4, -0.784, 2.4 },         // 2
  { 0.784, -1.4, 2.4 },         // 3
  { 0.0, -1.4, 2.4 },           // 4
  { 1.3375, 0.0, 2.53125 },     // 5
  { 1.3375, -0.749, 2.53125 },  // 6
  { 0.749, -1.3375, 2.53125 },  // 7
  { 0.0, -1.3375, 2.53125 },    // 8
  { 1.4375, 0.0, 2.53125 },     // 9
  { 1.4375, -0.805, 2.53125 },  // 10
  { 0.805, -1.4375, 2.53125 },  // 11
  { 0.0, -1.4375, 2.53125 },    // 12
  { 1.5, 0.0, 2.4 },            // 13
  { 1.5, -0.84, 2.4 },          // 14
  { 0.84, -1.5, 2.4 },          // 15
  { 0.0, -1.5, 2.4 },           // 16
  { -0.784, -1.4, 2.4 },        // 17
  { -1.4, -0.784, 2.4 },        // 18
  { -1.4, 0.0, 2.4 },           // 19
  { -0.749, -1.3375, 2.53125 }, // 20
  { -1.3375, -0.749, 2.53125 }, // 21
  { -1.3375, 0.0, 2.53125 },    // 22
  { -0.805, -1.4375, 2.53125 }, // 23
  { -1.4375, -0.805, 2.53125 }, // 24
  { -1.4375, 0.0, 2.53125 },    // 25
  { -0.84, -1.5, 2.4 },         // 26
  { -1.5, -0.84, 2.4 },         // 27
  { -1.5, 0.0, 2.4 },           // 28
  { -1.4, 0.784, 2.4 },         // 29
  { -0.784, 1.4, 2.4 },         // 30
  { 0.0, 1.4, 2.4 },            // 31
  { -1.3375, 0.749, 2.53125 },  // 32
  { -0.749, 1.3375, 2.53125 },  // 33
  { 0.0, 1.3375, 2.53125 },     // 34
  { -1.4375, 0.805, 2.53125 },  // 35
  { -0.805, 1.4375, 2.53125 },  // 36
  { 0.0, 1.4375, 2.53125 },     // 37
  { -1.5, 0.84, 2.4 },          // 38
  { -0.84, 1.5, 2.4 },          // 39
  { 0.0, 1.5, 2.4 },            // 40
  { 0.784, 1.4, 2.4 },          // 41
  { 1.4, 0.784, 2.4 },          // 42
  { 0.749, 1.3375, 2.53125 },   // 43
  { 1.3375, 0.749, 2.53125 },   // 44
  { 0.805, 1.4375, 2.53125 },   // 45
  { 1.4375, 0.805, 2.53125 },   // 46
  { 0.84, 1.5, 2.4 },           // 47
  { 1.5, 0.84, 2.4 },           // 48
  { 1.75, 0.0, 1.875 },         // 49
  { 1.75, -0.98, 1.875 },       // 50
  { 0.98, -1.75, 1.875 },       // 51
  { 0.0, -1.75, 1.875 },        // 52
  { 2.0, 0.0, 1.35 },           // 53
  { 2.0, -1.12, 1.35 },         // 54
  { 1.12, -2.0, 1.35 },         // 55
  { 0.0, -2.0, 1.35 },          // 56
  { 2.0, 0.0, 0.9 },            // 57
  { 2.0, -1.12, 0.9 },          // 58
  { 1.12, -2.0, 0.9 },          // 59
  { 0.0, -2.0, 0.9 },           // 60
  { -0.98, -1.75, 1.875 },      // 61
  { -1.75, -0.98, 1.875 },      // 62
  { -1.75, 0.0, 1.875 },        // 63
  { -1.12, -2.0, 1.35 },        // 64
  { -2.0, -1.12, 1.35 },        // 65
  { -2.0, 0.0, 1.35 },          // 66
  { -1.12, -2.0, 0.9 },         // 67
  { -2.0, -1.12, 0.9 },         // 68
  { -2.0, 0.0, 0.9 },           // 69
  { -1.75, 0.98, 1.875 },       // 70
  { -0.98, 1.75, 1.875 },       // 71
  { 0.0, 1.75, 1.875 },         // 72
  { -2.0, 1.12, 1.35 },         // 73
  { -1.12, 2.0, 1.35 },         // 74
  { 0.0, 2.0, 1.35 },           // 75
  { -2.0, 1.12, 0.9 },          // 76
  { -1.12, 2.0, 0.9 },          // 77
  { 0.0, 2.0, 0.9 },            // 78
  { 0.98, 1.75, 1.875 },        // 79
  { 1.75, 0.98, 1.875 },        // 80
  { 1.12, 2.0, 1.35 },          // 81
  { 2.0, 1.12, 1.35 },          // 82
  { 1.12, 2.0, 0.9 },           // 83
  { 2.0, 1.12, 0.9 },           // 84
  { 2.0, 0.0, 0.45 },           // 85
  { 2.0, -1.12, 0.45 },         // 86
  { 1.12, -2.0, 0.45 },         // 87
  { 0.0, -2.0, 0.45 },          // 88
  { 1.5, 0.0, 0.225 },          // 89
  { 1.5, -0.84, 0.225 },        // 90
  { 0.84, -1.5, 0.225 },        // 91
  { 0.0, -1.5, 0.225 },         // 92
  { 1.5, 0.0, 0.15 },           // 93
  { 1.5, -0.84, 0.15 },         // 94
  { 0.84, -1.5, 0.15 },         // 95
  { 0.0, -1.5, 0.15 },          // 96
  { -1.12, -2.0, 0.45 },        // 97
  { -2.0, -1.12, 0.45 },        // 98
  { -2.0, 0.0, 0.45 },          // 99
  { -0.84, -1.5, 0.225 },       // 100
  { -1.5, -0.84, 0.225 },       // 101
  { -1.5, 0.0, 0.225 },         // 102
  { -0.84, -1.5, 0.15 },        // 103
  { -1.5, -0.84, 0.15 },        // 104
  { -1.5, 0.0, 0.15 },          // 105
  { -2.0, 1.12, 0.45 },         // 106
  { -1.12, 2.0, 0.45 },         // 107
  { 0.0, 2.0, 0.45 },           // 108
  { -1.5, 0.84, 0.225 },        // 109
  { -0.84, 1.5, 0.225 },        // 110
  { 0.0, 1.5, 0.225 },          // 111
  { -1.5, 0.84, 0.15 },         // 112
  { -0.84, 1.5, 0.15 },         // 113
  { 0.0, 1.5, 0.15 },           // 114
  { 1.12, 2.0, 0.45 },          // 115
  { 2.0, 1.12, 0.45 },          // 116
  { 0.84, 1.5, 0.225 },         // 117
  { 1.5, 0.84, 0.225 },         // 118
  { 0.84, 1.5, 0.15 },          // 119
  { 1.5, 0.84, 0.15 },          // 120
  { -1.6, 0.0, 2.025 },         // 121
  { -1.6, -0.3, 2.025 },        // 122
  { -1.5, -0.3, 2.25 },         // 123
  { -1.5, 0.0, 2.25 },          // 124
  { -2.3, 0.0, 2.025 },         // 125
  { -2.3, -0.3, 2.025 },        // 126
  { -2.5, -0.3, 2.25 },         // 127
  { -2.5, 0.0, 2.25 },          // 128
  { -2.7, 0.0, 2.025 },         // 129
  { -2.7, -0.3, 2.025 },        // 130
  { -3.0, -0.3, 2.25 },         // 131
  { -3.0, 0.0, 2.25 },          // 132
  { -2.7, 0.0, 1.8 },           // 133
  { -2.7, -0.3, 1.8 },          // 134
  { -3.0, -0.3, 1.8 },          // 135
  { -3.0, 0.0, 1.8 },           // 136
  { -1.5, 0.3, 2.25 },          // 137
  { -1.6, 0.3, 2.025 },         // 138
  { -2.5, 0.3, 2.25 },          // 139
  { -2.3, 0.3, 2.025 },         // 140
  { -3.0, 0.3, 2.25 },          // 141
  { -2.7, 0.3, 2.025 },         // 142
  { -3.0, 0.3, 1.8 },           // 143
  { -2.7, 0.3, 1.8 },           // 144
  { -2.7, 0.0, 1.575 },         // 145
  { -2.7, -0.3, 1.575 },        // 146
  { -3.0, -0.3, 1.35 },         // 147
  { -3.0, 0.0, 1.35 },          // 148
  { -2.5, 0.0, 1.125 },         // 149
  { -2.5, -0.3, 1.125 },        // 150
  { -2.65, -0.3, 0.9375 },      // 151
  { -2.65, 0.0, 0.9375 },       // 152
  { -2.0, -0.3, 0.9 },          // 153
  { -1.9, -0.3, 0.6 },          // 154
  { -1.9, 0.0, 0.6 },           // 155
  { -3.0, 0.3, 1.35 },          // 156
  { -2.7, 0.3, 1.575 },         // 157
  { -2.65, 0.3, 0.9375 },       // 158
  { -2.5, 0.3, 1.125 },         // 159
  { -1.9, 0.3, 0.6 },           // 160
  { -2.0, 0.3, 0.9 },           // 161
  { 1.7, 0.0, 1.425 },          // 162
  { 1.7, -0.66, 1.425 },        // 163
  { 1.7, -0.66, 0.6 },          // 164
  { 1.7, 0.0, 0.6 },            // 165
  { 2.6, 0.0, 1.425 },          // 166
  { 2.6, -0.66, 1.425 },        // 167
  { 3.1, -0.66, 0.825 },        // 168
  { 3.1, 0.0, 0.825 },          // 169
  { 2.3, 0.0, 2.1 },            // 170
  { 2.3, -0.25, 2.1 },          // 171
  { 2.4, -0.25, 2.025 },        // 172
  { 2.4, 0.0, 2.025 },          // 173
  { 2.7, 0.0, 2.4 },            // 174
  { 2.7, -0.25, 2.4 },          // 175
  { 3.3, -0.25, 2.4 },          // 176
  { 3.3, 0.0, 2.4 },            // 177
  { 1.7, 0.66, 0.6 },           // 178
  { 1.7, 0.66, 1.425 },         // 179
  { 3.1, 0.66, 0.825 },         // 180
  { 2.6, 0.66, 1.425 },         // 181
  { 2.4, 0.25, 2.025 },         // 182
  { 2.3, 0.25, 2.1 },           // 183
  { 3.3, 0.25, 2.4 },           // 184
  { 2.7, 0.25, 2.4 },           // 185
  { 2.8, 0.0, 2.475 },          // 186
  { 2.8, -0.25, 2.475 },        // 187
  { 3.525, -0.25, 2.49375 },    // 188
  { 3.525, 0.0, 2.49375 },      // 189
  { 2.9, 0.0, 2.475 },          // 190
  { 2.9, -0.15, 2.475 },        // 191
  { 3.45, -0.15, 2.5125 },      // 192
  { 3.45, 0.0, 2.5125 },        // 193
  { 2.8, 0.0, 2.4 },            // 194
  { 2.8, -0.15, 2.4 },          // 195
  { 3.2, -0.15, 2.4 },          // 196
  { 3.2, 0.0, 2.4 },            // 197
  { 3.525, 0.25, 2.49375 },     // 198
  { 2.8, 0.25, 2.475 },         // 199
  { 3.45, 0.15, 2.5125 },       // 200
  { 2.9, 0.15, 2.475 },         // 201
  { 3.2, 0.15, 2.4 },           // 202
  { 2.8, 0.15, 2.4 },           // 203
  { 0.0, 0.0, 3.15 },           // 204
  { 0.0, -0.002, 3.15 },        // 205 (unused)
  { 0.002, 0.0, 3.15 },         // 206 (unused)
  { 0.8, 0.0, 3.15 },           // 207
  { 0.8, -0.45, 3.15 },         // 208
  { 0.45, -0.8, 3.15 },         // 209
  { 0.0, -0.8, 3.15 },          // 210
  { 0.0, 0.0, 2.85 },           // 211
  { 0.2, 0.0, 2.7 },            // 212
  { 0.2, -0.112, 2.7 },         // 213
  { 0.112, -0.2, 2.7 },         // 214
  { 0.0, -0.2, 2.7 },           // 215
  { -0.002, 0.0, 3.15 },        // 216 (unused)
  { -0.45, -0.8, 3.15 },        // 217
  { -0.8, -0.45, 3.15 },        // 218
  { -0.8, 0.0, 3.15 },          // 219
  { -0.112, -0.2, 2.7 },        // 220
  { -0.2, -0.112, 2.7 },        // 221
  { -0.2, 0.0, 2.7 },           // 222
  { 0.0, 0.002, 3.15 },         // 223 (unused)
  { -0.8, 0.45, 3.15 },         // 224
  { -0.45, 0.8, 3.15 },         // 225
  { 0.0, 0.8, 3.15 },           // 226
  { -0.2, 0.112, 2.7 },         // 227
  { -0.112, 0.2, 2.7 },         // 228
  { 0.0, 0.2, 2.7 },            // 229
  { 0.45, 0.8, 3.15 },          // 230
  { 0.8, 0.45, 3.15 },          // 231
  { 0.112, 0.2, 2.7 },          // 232
  { 0.2, 0.112, 2.7 },          // 233
  { 0.4, 0.0, 2.55 },           // 234
  { 0.4, -0.224, 2.55 },        // 235
  { 0.224, -0.4, 2.55 },        // 236
  { 0.0, -0.4, 2.55 },          // 237
  { 1.3, 0.0, 2.55 },           // 238
  { 1.3, -0.728, 2.55 },        // 239
  { 0.728, -1.3, 2.55 },        // 240
  { 0.0, -1.3, 2.55 },          // 241
  { 1.3, 0.0, 2.4 },            // 242
  { 1.3, -0.728, 2.4 },         // 243
  { 0.728, -1.3, 2.4 },         // 244
  { 0.0, -1.3, 2.4 },           // 245
  { -0.224, -0.4, 2.55 },       // 246
  { -0.4, -0.224, 2.55 },       // 247
  { -0.4, 0.0, 2.55 },          // 248
  { -0.728, -1.3, 2.55 },       // 249
  { -1.3, -0.728, 2.55 },       // 250
  { -1.3, 0.0, 2.55 },          // 251
  { -0.728, -1.3, 2.4 },        // 252
  { -1.3, -0.728, 2.4 },        // 253
  { -1.3, 0.0, 2.4 },           // 254
  { -0.4, 0.224, 2.55 },        // 255
  { -0.224, 0.4, 2.55 },        // 256
  { 0.0, 0.4, 2.55 },           // 257
  { -1.3, 0.728, 2.55 },        // 258
  { -0.728, 1.3, 2.55 },        // 259
  { 0.0, 1.3, 2.55 },           // 260
  { -1.3, 0.728, 2.4 },         // 261
  { -0.728, 1.3, 2.4 },         // 262
  { 0.0, 1.3, 2.4 },            // 263
  { 0.224, 0.4, 2.55 },         // 264
  { 0.4, 0.224, 2.55 },         // 265
  { 0.728, 1.3, 2.55 },         // 266
  { 1.3, 0.728, 2.55 },         // 267
  { 0.728, 1.3, 2.4 },          // 268
  { 1.3, 0.728, 2.4 },          // 269
  { 0.0, 0.0, 0.0 },            // 270
  { 1.5, 0.0, 0.15 },           // 271
  { 1.5, 0.84, 0.15 },          // 272
  { 0.84, 1.5, 0.15 },          // 273
  { 0.0, 1.5, 0.15 },           // 274
  { 1.5, 0.0, 0.075 },          // 275
  { 1.5, 0.84, 0.075 },         // 276
  { 0.84, 1.5, 0.075 },         // 277
  { 0.0, 1.5, 0.075 },          // 278
  { 1.425, 0.0, 0.0 },          // 279
  { 1.425, 0.798, 0.0 },        // 280
  { 0.798, 1.425, 0.0 },        // 281
  { 0.0, 1.425, 0.0 },          // 282
  { -0.84, 1.5, 0.15 },         // 283
  { -1.5, 0.84, 0.15 },         // 284
  { -1.5, 0.0, 0.15 },          // 285
  { -0.84, 1.5, 0.075 },        // 286
  { -1.5, 0.84, 0.075 },        // 287
  { -1.5, 0.0, 0.075 },         // 288
  { -0.798, 1.425, 0.0 },       // 289
  { -1.425, 0.798, 0.0 },       // 290
  { -1.425, 0.0, 0.0 },         // 291
  { -1.5, -0.84, 0.15 },        // 292
  { -0.84, -1.5, 0.15 },        // 293
  { 0.0, -1.5, 0.15 },          // 294
  { -1.5, -0.84, 0.075 },       // 295
  { -0.84, -1.5, 0.075 },       // 296
  { 0.0, -1.5, 0.075 },         // 297
  { -1.425, -0.798, 0.0 },      // 298
  { -0.798, -1.425, 0.0 },      // 299
  { 0.0, -1.425, 0.0 },         // 300
  { 0.84, -1.5, 0.15 },         // 301
  { 1.5, -0.84, 0.15 },         // 302
  { 0.84, -1.5, 0.075 },        // 303
  { 1.5, -0.84, 0.075 },        // 304
  { 0.798, -1.425, 0.0 },       // 305
  { 1.425, -0.798, 0.0 },       // 306
};

// ---------------------------------------------------------------------------------------------
// Parts: the sheets that are welded and oriented independently (see psl_teapot.h).
// ---------------------------------------------------------------------------------------------
enum Part : int
{
  Shell = 0, // rim, body, bottom
  Lid = 1,   // knob and lid
  Handle = 2,
  Spout = 3,
  NumberOfParts = 4
};

int PartOfPatch(int patch)
{
  if (patch < 12 || patch >= TeapotFirstBottomPatch)
  {
    return Shell;
  }
  if (patch < 16)
  {
    return Handle;
  }
  if (patch < 20)
  {
    return Spout;
  }
  return Lid;
}

// A direction d per part such that, at the part's vertex that maximises d . p (an interior point
// of the sheet, where the tangent plane is perpendicular to d), the outward normal is +d.
const double PartOutwardProbe[NumberOfParts][3] = {
  { 1.0, 0.0, 0.0 },  // shell: the body's widest point (2, 0, 0.9)
  { 0.0, 0.0, 1.0 },  // lid: the knob's pole (0, 0, 3.15)
  { -1.0, 0.0, 0.0 }, // handle: its outermost point (-3, 0, 1.8)
  { 1.0, 0.0, 0.0 },  // spout: the front of its tip
};

struct Vec3
{
  double x, y, z;
};

inline Vec3 operator+(const Vec3& a, const Vec3& b)
{
  return { a.x + b.x, a.y + b.y, a.z + b.z };
}
inline Vec3 operator-(const Vec3& a, const Vec3& b)
{
  return { a.x - b.x, a.y - b.y, a.z - b.z };
}
inline Vec3 operator*(double s, const Vec3& a)
{
  return { s * a.x, s * a.y, s * a.z };
}
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
}
inline double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}

// Cubic Bernstein basis and its derivative at t.
void Bernstein(double t, double b[4], double db[4])
{
  const double s = 1.0 - t;
  b[0] = s * s * s;
  b[1] = 3.0 * t * s * s;
  b[2] = 3.0 * t * t * s;
  b[3] = t * t * t;
  db[0] = -3.0 * s * s;
  db[1] = 3.0 * s * s - 6.0 * t * s;
  db[2] = 6.0 * t * s - 3.0 * t * t;
  db[3] = 3.0 * t * t;
}

// Evaluate a patch (16 control points, row-major: row = v index, column = u index).
void EvaluatePatch(const Vec3 cp[16], double u, double v, Vec3& p, Vec3& pu, Vec3& pv)
{
  double bu[4], dbu[4], bv[4], dbv[4];
  Bernstein(u, bu, dbu);
  Bernstein(v, bv, dbv);
  p = pu = pv = Vec3{ 0.0, 0.0, 0.0 };
  for (int row = 0; row < 4; ++row)
  {
    Vec3 c{ 0.0, 0.0, 0.0 };  // the row's curve at u
    Vec3 dc{ 0.0, 0.0, 0.0 }; // its u derivative
    for (int col = 0; col < 4; ++col)
    {
      const Vec3& q = cp[4 * row + col];
      c = c + bu[col] * q;
      dc = dc + dbu[col] * q;
    }
    p = p + bv[row] * c;
    pu = pu + bv[row] * dc;
    pv = pv + dbv[row] * c;
  }
}

// dP/du x dP/dv normalised; false where it degenerates.
bool PatchNormal(const Vec3 cp[16], double u, double v, Vec3& n)
{
  Vec3 p, pu, pv;
  EvaluatePatch(cp, u, v, p, pu, pv);
  const double lu = Norm(pu);
  const double lv = Norm(pv);
  const Vec3 c = Cross(pu, pv);
  const double lc = Norm(c);
  // Reject vanishing derivatives and (nearly) parallel ones: sin(angle) below 1e-9.
  if (!(lu > 1e-9 && lv > 1e-9 && lc > 1e-9 * lu * lv) || !std::isfinite(lc))
  {
    return false;
  }
  n = (1.0 / lc) * c;
  return true;
}

// The analytic normal at (u, v); where it degenerates, the normal at a parameter nudged into the
// patch (the limit normal at a pole of a smooth patch).
bool RobustPatchNormal(const Vec3 cp[16], double u, double v, Vec3& n)
{
  if (PatchNormal(cp, u, v, n))
  {
    return true;
  }
  for (double delta : { 1e-4, 1e-3, 1e-2 })
  {
    const double un = u < 0.5 ? u + delta : u - delta;
    const double vn = v < 0.5 ? v + delta : v - delta;
    // Nudge v only, u only, then both: the pole rows collapse along u, so nudging v suffices.
    if (PatchNormal(cp, u, vn, n) || PatchNormal(cp, un, v, n) || PatchNormal(cp, un, vn, n))
    {
      return true;
    }
  }
  return false;
}

// Welding of vertices by quantised position, per part.
class Welder
{
public:
  explicit Welder(double tolerance)
    : Tolerance(tolerance)
    , Cell(10.0 * tolerance)
  {}

  // The id of the vertex at p in part `part`, adding it if new.
  unsigned Insert(int part, const Vec3& p)
  {
    const std::int64_t qx = this->Quantise(p.x);
    const std::int64_t qy = this->Quantise(p.y);
    const std::int64_t qz = this->Quantise(p.z);
    const double tol2 = this->Tolerance * this->Tolerance;
    for (int dz = -1; dz <= 1; ++dz)
    {
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          auto it = this->Cells.find(Key{ part, qx + dx, qy + dy, qz + dz });
          if (it == this->Cells.end())
          {
            continue;
          }
          for (unsigned id : it->second)
          {
            const Vec3 d = this->Points[id] - p;
            if (Dot(d, d) <= tol2)
            {
              return id;
            }
          }
        }
      }
    }
    const unsigned id = this->Append(p);
    this->Cells[Key{ part, qx, qy, qz }].push_back(id);
    return id;
  }

  // Add a vertex known to be distinct from all others that will ever be inserted.
  unsigned Append(const Vec3& p)
  {
    const unsigned id = static_cast<unsigned>(this->Points.size());
    this->Points.push_back(p);
    return id;
  }

  std::vector<Vec3> Points;

private:
  struct Key
  {
    int part;
    std::int64_t x, y, z;
    bool operator==(const Key& o) const
    {
      return part == o.part && x == o.x && y == o.y && z == o.z;
    }
  };
  struct KeyHash
  {
    std::size_t operator()(const Key& k) const
    {
      std::uint64_t h = static_cast<std::uint64_t>(k.part) * 0x9E3779B97F4A7C15ull;
      for (std::int64_t c : { k.x, k.y, k.z })
      {
        h ^= static_cast<std::uint64_t>(c) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
      }
      return static_cast<std::size_t>(h);
    }
  };

  std::int64_t Quantise(double c) const
  {
    return static_cast<std::int64_t>(std::floor(c / this->Cell));
  }

  double Tolerance;
  double Cell;
  std::unordered_map<Key, std::vector<unsigned>, KeyHash> Cells;
};

struct ZeroBased
{
  int Patches[TeapotNumberOfPatches][16];
};

const ZeroBased& ZeroBasedPatches()
{
  static const ZeroBased table = [] {
    ZeroBased t{};
    for (int p = 0; p < TeapotNumberOfPatches; ++p)
    {
      for (int k = 0; k < 16; ++k)
      {
        t.Patches[p][k] = NewellPatches[p][k] - 1;
      }
    }
    return t;
  }();
  return table;
}

} // namespace

const int (&TeapotPatches())[TeapotNumberOfPatches][16]
{
  return ZeroBasedPatches().Patches;
}

const double (&TeapotControlPoints())[TeapotNumberOfControlPoints][3]
{
  return NewellVertices;
}

std::size_t TeapotTriangleCount(int resolution, bool includeBottom)
{
  const std::size_t r = static_cast<std::size_t>(std::max(resolution, 1));
  const std::size_t patches = includeBottom ? 32 : 28;
  const std::size_t poles = includeBottom ? 8 : 4; // patches with a collapsed edge
  return 2 * patches * r * r - poles * r;
}

namespace {
// One Bezier patch sampled on the grid: welded vertex ids, analytic normals, valid samples (not
// on a collapsed edge), its triangles and its border edges.
struct PatchSamples
{
  std::vector<unsigned> ids;
  std::vector<Vec3> normals;
  std::vector<char> valid;
  std::vector<std::array<unsigned, 3>> tris;
  // The patch's border edges (grid boundary), directed as the triangles traverse them.
  std::vector<std::array<unsigned, 2>> border;
};

// relation[p][q]: 0 unknown, +1 consistent, -1 opposite (q must be flipped relative to p), from
// the border edges two patches share (consistent when they traverse it in opposite directions).
std::vector<std::vector<int>> PatchRelations(const std::vector<PatchSamples>& samples)
{
  const int numPatches = static_cast<int>(samples.size());
  struct EdgeUse
  {
    int patch;
    bool forward; // traversed from the lower to the higher vertex id
  };
  std::unordered_map<std::uint64_t, std::vector<EdgeUse>> edges;
  for (int p = 0; p < numPatches; ++p)
  {
    for (const auto& e : samples[p].border)
    {
      const unsigned a = e[0];
      const unsigned b = e[1];
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      edges[key].push_back(EdgeUse{ p, a < b });
    }
  }
  std::vector<std::vector<int>> relation(numPatches, std::vector<int>(numPatches, 0));
  for (const auto& entry : edges)
  {
    const std::vector<EdgeUse>& uses = entry.second;
    for (std::size_t x = 0; x < uses.size(); ++x)
    {
      for (std::size_t y = x + 1; y < uses.size(); ++y)
      {
        if (uses[x].patch != uses[y].patch)
        {
          const int rel = uses[x].forward != uses[y].forward ? 1 : -1;
          relation[uses[x].patch][uses[y].patch] = rel;
          relation[uses[y].patch][uses[x].patch] = rel;
        }
      }
    }
  }
  return relation;
}

// +1 (keep) or -1 (flip) per patch: consistent within each connected component, which is then
// oriented outward (step 3).
std::vector<int> OrientPatches(const std::vector<std::vector<int>>& relation,
  const std::vector<PatchSamples>& samples, const std::vector<Vec3>& verts)
{
  const int numPatches = static_cast<int>(samples.size());
  std::vector<int> sign(numPatches, 0); // +1 keep, -1 flip
  for (int root = 0; root < numPatches; ++root)
  {
    if (sign[root] != 0)
    {
      continue;
    }
    // Flood the connected component of `root`.
    std::vector<int> component{ root };
    sign[root] = 1;
    for (std::size_t c = 0; c < component.size(); ++c)
    {
      const int p = component[c];
      for (int q = 0; q < numPatches; ++q)
      {
        if (relation[p][q] != 0 && sign[q] == 0)
        {
          sign[q] = sign[p] * relation[p][q];
          component.push_back(q);
        }
      }
    }
    // 3. Orient the component outward: at the vertex that maximises d . p for the part's probe
    //    direction d, the normal must point along d.
    const double* d = PartOutwardProbe[PartOfPatch(root)];
    const Vec3 dir{ d[0], d[1], d[2] };
    double best = -std::numeric_limits<double>::infinity();
    unsigned bestId = 0;
    for (int p : component)
    {
      for (unsigned id : samples[p].ids)
      {
        const double h = Dot(verts[id], dir);
        if (h > best)
        {
          best = h;
          bestId = id;
        }
      }
    }
    double flux = 0.0;
    for (int p : component)
    {
      const PatchSamples& s = samples[p];
      for (std::size_t k = 0; k < s.ids.size(); ++k)
      {
        if (s.ids[k] == bestId && s.valid[k])
        {
          flux += sign[p] * Dot(s.normals[k], dir);
        }
      }
    }
    if (flux < 0.0)
    {
      for (int p : component)
      {
        sign[p] = -sign[p];
      }
    }
  }

  return sign;
}
}

TriMesh TessellateTeapot(int resolution, bool includeBottom)
{
  const int r = std::max(resolution, 1);
  const int n = r + 1; // grid points per patch edge
  const int numPatches = includeBottom ? TeapotNumberOfPatches : TeapotFirstBottomPatch;
  const auto& patches = TeapotPatches();

  // 1. Sample every patch: positions, analytic normals (per patch parametrisation), welded ids.
  std::vector<PatchSamples> samples(numPatches);
  Welder welder(1e-6);
  for (int p = 0; p < numPatches; ++p)
  {
    Vec3 cp[16];
    for (int k = 0; k < 16; ++k)
    {
      const double* q = NewellVertices[patches[p][k]];
      cp[k] = Vec3{ q[0], q[1], q[2] };
    }
    PatchSamples& s = samples[p];
    s.ids.resize(n * n);
    s.normals.resize(n * n);
    s.valid.resize(n * n);
    for (int j = 0; j < n; ++j)
    {
      const double v = static_cast<double>(j) / r;
      for (int i = 0; i < n; ++i)
      {
        const double u = static_cast<double>(i) / r;
        Vec3 pt, pu, pv;
        EvaluatePatch(cp, u, v, pt, pu, pv);
        const int k = j * n + i;
        // Only points on the patch border can coincide with other points (seams and the
        // collapsed pole rows); interior points are added without a look-up.
        const bool border = i == 0 || i == r || j == 0 || j == r;
        s.ids[k] = border ? welder.Insert(PartOfPatch(p), pt) : welder.Append(pt);
        s.valid[k] = RobustPatchNormal(cp, u, v, s.normals[k]) ? 1 : 0;
      }
    }
    // Two triangles per grid quad, counter-clockwise in (u, v), i.e. right-handed about
    // dP/du x dP/dv. Triangles with a repeated (welded) vertex are dropped.
    for (int j = 0; j < r; ++j)
    {
      for (int i = 0; i < r; ++i)
      {
        const unsigned a = s.ids[j * n + i];
        const unsigned b = s.ids[j * n + i + 1];
        const unsigned c = s.ids[(j + 1) * n + i + 1];
        const unsigned d = s.ids[(j + 1) * n + i];
        for (const std::array<unsigned, 3>& t :
          { std::array<unsigned, 3>{ a, b, c }, std::array<unsigned, 3>{ a, c, d } })
        {
          if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0])
          {
            s.tris.push_back(t);
          }
        }
        // Border edges, in the direction of the triangles using them (only those can be shared
        // with another patch). Where the v = 0 row collapsed, b == a and the edge b->c is the
        // kept triangle's edge a->c; edges with coincident ends are skipped.
        const std::array<unsigned, 2> sides[4] = { { a, b }, { b, c }, { c, d }, { d, a } };
        const bool onBorder[4] = { j == 0, i == r - 1, j == r - 1, i == 0 };
        for (int e = 0; e < 4; ++e)
        {
          if (onBorder[e] && sides[e][0] != sides[e][1])
          {
            s.border.push_back(sides[e]);
          }
        }
      }
    }
  }
  const std::vector<Vec3>& verts = welder.Points;
  const std::size_t numVerts = verts.size();

  // 2. Make the patch orientations consistent across shared seams. Two patches sharing an edge
  //    are consistently oriented when they traverse it in opposite directions.
  const std::vector<std::vector<int>> relation = PatchRelations(samples);
  const std::vector<int> sign = OrientPatches(relation, samples, verts);

  // 4. Apply the orientation, accumulate the welded vertex normals, and emit the mesh.
  TriMesh mesh;
  std::vector<Vec3> accum(numVerts, Vec3{ 0.0, 0.0, 0.0 });
  std::vector<Vec3> faceAccum(numVerts, Vec3{ 0.0, 0.0, 0.0 });
  mesh.tris.reserve(3 * TeapotTriangleCount(r, includeBottom));
  mesh.patchIds.reserve(TeapotTriangleCount(r, includeBottom));
  for (int p = 0; p < numPatches; ++p)
  {
    const PatchSamples& s = samples[p];
    for (std::size_t k = 0; k < s.ids.size(); ++k)
    {
      if (s.valid[k])
      {
        accum[s.ids[k]] = accum[s.ids[k]] + static_cast<double>(sign[p]) * s.normals[k];
      }
    }
    for (auto t : s.tris)
    {
      if (sign[p] < 0)
      {
        std::swap(t[1], t[2]);
      }
      // Area-weighted face normal, the fallback for vertices without an analytic normal.
      const Vec3 fn = Cross(verts[t[1]] - verts[t[0]], verts[t[2]] - verts[t[0]]);
      for (unsigned id : t)
      {
        faceAccum[id] = faceAccum[id] + fn;
        mesh.tris.push_back(id);
      }
      mesh.patchIds.push_back(p);
    }
  }
  mesh.points.resize(3 * numVerts);
  mesh.normals.resize(3 * numVerts);
  for (std::size_t v = 0; v < numVerts; ++v)
  {
    Vec3 nv = accum[v];
    double len = Norm(nv);
    if (!(len > 1e-6) || !std::isfinite(len))
    {
      nv = faceAccum[v];
      len = Norm(nv);
    }
    if (!(len > 0.0) || !std::isfinite(len))
    {
      nv = Vec3{ 0.0, 0.0, 1.0 }; // unreachable for the teapot; keeps the contract
      len = 1.0;
    }
    nv = (1.0 / len) * nv;
    mesh.points[3 * v + 0] = static_cast<float>(verts[v].x);
    mesh.points[3 * v + 1] = static_cast<float>(verts[v].y);
    mesh.points[3 * v + 2] = static_cast<float>(verts[v].z);
    mesh.normals[3 * v + 0] = static_cast<float>(nv.x);
    mesh.normals[3 * v + 1] = static_cast<float>(nv.y);
    mesh.normals[3 * v + 2] = static_cast<float>(nv.z);
  }
  return mesh;
}

void TeapotBounds(const TriMesh& mesh, double b[6])
{
  const std::size_t nv = mesh.points.size() / 3;
  if (nv == 0)
  {
    b[0] = b[2] = b[4] = 1.0;
    b[1] = b[3] = b[5] = -1.0;
    return;
  }
  for (int c = 0; c < 3; ++c)
  {
    b[2 * c] = std::numeric_limits<double>::max();
    b[2 * c + 1] = std::numeric_limits<double>::lowest();
  }
  for (std::size_t v = 0; v < nv; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double x = mesh.points[3 * v + c];
      b[2 * c] = std::min(b[2 * c], x);
      b[2 * c + 1] = std::max(b[2 * c + 1], x);
    }
  }
}

} // namespace psl
