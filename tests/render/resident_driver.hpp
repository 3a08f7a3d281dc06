#pragma once
// Under ASan (.ci/run): keep Mesa's DRI driver loaded for the whole process.
// eglTerminate unloads it, and LeakSanitizer cannot name, nor suppress, the
// allocations of a library that is gone (tests/lsan.supp names Mesa's libraries).
#include <dlfcn.h>

#if defined(__SANITIZE_ADDRESS__)
namespace {
[[maybe_unused]] const void* const kResidentDriver =
    ::dlopen("/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so", RTLD_LAZY | RTLD_NODELETE);
}  // namespace
#endif
