#include <lwv/plugin.hpp>

#include "cuda_renderer.hpp"

LWV_PLUGIN(lwv::PluginKind::Renderer, lwv::cuda::CudaRenderer, "cuda", "0.1.0",
           "CUDA raycaster with the CPU reference's sampling: local transfer functions at GPU speed")
