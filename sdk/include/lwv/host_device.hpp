// LWV_HOST_DEVICE: a function compiled for the host and, in a CUDA renderer (nvcc), for the
// device too — one formula for both, so that the renderers agree by construction.
#pragma once

#ifndef LWV_HOST_DEVICE
#if defined(__CUDACC__)
#define LWV_HOST_DEVICE __host__ __device__
#else
#define LWV_HOST_DEVICE
#endif
#endif
