#include <lwv/plugin.hpp>

#include "cpu_renderer.hpp"

LWV_PLUGIN(lwv::PluginKind::Renderer, lwv::cpu::CpuRenderer, "cpu", "0.1.0",
           "CPU reference raycaster: local transfer functions, float or double precision")
