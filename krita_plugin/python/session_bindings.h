// toonalgo.Session for the Python module (session_bindings.cpp).
#pragma once

#include <pybind11/pybind11.h>

namespace toonalgo {

void bindSession(pybind11::module_& m);

}  // namespace toonalgo
