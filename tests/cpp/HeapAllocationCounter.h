#pragma once

// Counts every heap allocation of the process: malloc, calloc and realloc
// (Eigen and Pinocchio allocate through them; operator new calls malloc).
// glibc's own entry points do the work. Include it in exactly one translation
// unit of a binary (it defines the functions), never in a sanitizer build.
//
// A test may also name code (attributed_code: parts of a library's file name
// or of a function's name): the allocations whose call stack passes through
// it are then counted apart as well, in heap_allocations_attributed, to tell
// a dependency's documented allocations from everyone else's.
#include <atomic>
#include <cstddef>
#include <cstdlib> // glibc declares malloc first; the definitions below follow it
#include <cstring>

#include <dlfcn.h>
#include <execinfo.h>

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);

namespace orca::test {
inline std::atomic<long> heap_allocations{0};
inline std::atomic<long> heap_allocations_attributed{0};
inline const char* attributed_code[2] = {nullptr, nullptr}; ///< set before counting, cleared after

inline bool isAttributed(const Dl_info& info)
{
    for (const char* code : attributed_code)
        if (code && ((info.dli_fname && std::strstr(info.dli_fname, code)) ||
                     (info.dli_sname && std::strstr(info.dli_sname, code))))
            return true;
    return false;
}

/// Counts one allocation, and whether the attributed code is on its stack.
inline void countAllocation()
{
    heap_allocations.fetch_add(1, std::memory_order_relaxed);
    static thread_local bool walking = false; // backtrace's own first allocations
    if (!attributed_code[0] || walking)
        return;
    walking = true;
    void* frames[64];
    const int depth = backtrace(frames, 64);
    for (int i = 0; i < depth; ++i) {
        Dl_info info{};
        if (dladdr(frames[i], &info) && isAttributed(info)) {
            heap_allocations_attributed.fetch_add(1, std::memory_order_relaxed);
            break;
        }
    }
    walking = false;
}
} // namespace orca::test

extern "C" void* malloc(std::size_t size)
{
    orca::test::countAllocation();
    return __libc_malloc(size);
}

extern "C" void* calloc(std::size_t count, std::size_t size)
{
    orca::test::countAllocation();
    return __libc_calloc(count, size);
}

extern "C" void* realloc(void* pointer, std::size_t size)
{
    orca::test::countAllocation();
    return __libc_realloc(pointer, size);
}
