// Declares an ABI number this host does not speak; the host must refuse it before touching any
// C++ type from it.
#include <lwm/plugin.hpp>

extern "C" BOOST_SYMBOL_EXPORT const int lwm_plugin_abi = 999;
extern "C" BOOST_SYMBOL_EXPORT const void* lwm_plugin_manifest() { return nullptr; }
