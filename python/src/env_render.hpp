#pragma once
// _lwm.render and _lwm.cameras (python/src/env_render.cpp).
#include "convert.hpp"
#include "env_core.hpp"

namespace lwm::py {

void bind_render(pybind11::module_& m);

}  // namespace lwm::py
