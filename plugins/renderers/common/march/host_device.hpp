// What the host-and-device headers of this folder build on: LWV_HOST_DEVICE (the SDK's: empty in
// a host compiler, __host__ __device__ under nvcc) and the few standard functions they need,
// spelled so that both compilers take them. Each has the standard's exact semantics (std::min
// returns the first argument on ties, std::clamp compares as written), so the CPU renderer's
// results do not change by calling these instead.
#pragma once

#include <cmath>
#include <cstdint>

#include <lwv/renderer.hpp>  // LWV_HOST_DEVICE, ShadingModel

/// Inlined wherever called: these functions are the inner loop of both renderers (out of line,
/// the CPU renderer's frames took 30 % longer).
#if defined(__CUDACC__)
#define LWV_MARCH_INLINE __forceinline__
#else
#define LWV_MARCH_INLINE [[gnu::always_inline]] inline
#endif

namespace lwv::rendering::hd {

template <typename T>
LWV_HOST_DEVICE constexpr T minOf(T a, T b) { return b < a ? b : a; }
template <typename T>
LWV_HOST_DEVICE constexpr T maxOf(T a, T b) { return a < b ? b : a; }
template <typename T>
LWV_HOST_DEVICE constexpr T clampTo(T v, T lo, T hi) { return v < lo ? lo : (hi < v ? hi : v); }

#if defined(__CUDA_ARCH__)
LWV_HOST_DEVICE inline float absOf(float x) { return fabsf(x); }
LWV_HOST_DEVICE inline double absOf(double x) { return fabs(x); }
LWV_HOST_DEVICE inline float squareRoot(float x) { return sqrtf(x); }
LWV_HOST_DEVICE inline double squareRoot(double x) { return sqrt(x); }
LWV_HOST_DEVICE inline float power(float x, float y) { return powf(x, y); }
LWV_HOST_DEVICE inline double power(double x, double y) { return pow(x, y); }
LWV_HOST_DEVICE inline float ceiling(float x) { return ceilf(x); }
LWV_HOST_DEVICE inline double ceiling(double x) { return ceil(x); }
#else
inline float absOf(float x) { return std::abs(x); }  // a bit mask, where v < 0 ? −v : v is a compare and a blend
inline double absOf(double x) { return std::abs(x); }
inline float squareRoot(float x) { return std::sqrt(x); }
inline double squareRoot(double x) { return std::sqrt(x); }
inline float power(float x, float y) { return std::pow(x, y); }
inline double power(double x, double y) { return std::pow(x, y); }
inline float ceiling(float x) { return std::ceil(x); }
inline double ceiling(double x) { return std::ceil(x); }
#endif

/// floor(max(x, 0)) by truncation: std::floor is a library call on baseline x86-64 (no SSE4.1).
template <typename Real>
LWV_HOST_DEVICE inline std::int64_t floorNonNegative(Real x) { return x > 0 ? static_cast<std::int64_t>(x) : 0; }

/// The largest finite value of float or double (std::numeric_limits is not device code).
template <typename Real>
LWV_HOST_DEVICE constexpr Real largest() { return sizeof(Real) == sizeof(float) ? Real(3.40282347e38f) : Real(1.7976931348623157e308); }

}  // namespace lwv::rendering::hd
