// A valid descriptor and nothing to call.
#include "triaxcal/abi.hpp"

extern "C" TRIAXCAL_API const triaxcal::abi_descriptor triaxcal_abi_descriptor;
extern "C" TRIAXCAL_API const triaxcal::abi_descriptor triaxcal_abi_descriptor{
    triaxcal::abi_magic, triaxcal::abi_major, triaxcal::abi_minor, "no-factory", "method", "1.0.0"};
