// lwv SDK — version of the plugin ABI.
//
// A plugin records the ABI it was compiled against in its descriptor (see plugin.hpp). The host
// accepts a plugin when the MAJOR numbers are equal and the plugin's MINOR is not newer than the
// host's: MINOR grows when the SDK only adds (new virtuals appended at the end of an interface,
// new descriptor fields after the stable prefix); MAJOR grows on any other change.
#pragma once

#include <cstddef>  // defines the libstdc++ macros read below

#define LWV_SDK_ABI_MAJOR 1
#define LWV_SDK_ABI_MINOR 5  // 1.1: Scene::property, Renderer::updateTransferFunction2D, ::updateLitSpheres; 1.2: Renderer::updateLabels; 1.3: Camera::roll; 1.4: Renderer::setCancelFlag; 1.5: RenderStats::voxelLayout, ::gradients, ::voxelBytes

// The interfaces are C++ classes, so a plugin must also be built with the host's C++ standard
// library ABI. The tag names it; the host refuses a plugin whose tag differs.
#if defined(_GLIBCXX_USE_CXX11_ABI) && _GLIBCXX_USE_CXX11_ABI
#define LWV_CXX_ABI_TAG "libstdc++-cxx11"
#elif defined(__GLIBCXX__)
#define LWV_CXX_ABI_TAG "libstdc++-old"
#elif defined(_LIBCPP_VERSION)
#define LWV_CXX_ABI_TAG "libc++"
#else
#define LWV_CXX_ABI_TAG "unknown"
#endif
