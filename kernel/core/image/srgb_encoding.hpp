// Linear [0,1] → 8-bit sRGB, the bytes every PNG and every frame on screen carries. The rule is
// round(255 · sRGB(clamp(c))) (IEC 61966-2-1's curve); the encoder gives exactly its bytes without
// a pow() per channel: a linear value's byte is the number of thresholds at or below it, the
// thresholds being where the rule's byte steps up (found once, by bisection on the rule itself).
// A 700×730 frame took 16 ms to convert with pow(); the studio converts every frame it shows.
#pragma once

#include <cstddef>
#include <cstdint>

namespace lwv::kernel {

/// The reference rule (pow), for the thresholds and the tests. NaN gives 0.
std::uint8_t encodeSrgbByRule(float linear);

/// The same byte as encodeSrgbByRule for every float, by table.
std::uint8_t encodeSrgb(float linear);

/// Premultiplied linear RGBA floats → straight sRGB RGBA bytes (colour ÷ alpha encoded, 0 where
/// alpha is 0; alpha round(255 · clamp(alpha)), as lround rounds): what a PNG and a frame on
/// screen hold. The per-pixel loop of every conversion, here so that the encoding inlines.
void encodeSrgbPixels(const float* rgba, std::size_t pixels, std::uint8_t* out);

}  // namespace lwv::kernel
