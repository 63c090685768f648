#pragma once

// Counts every heap allocation of the process: malloc, calloc and realloc
// (Eigen and Pinocchio allocate through them; operator new calls malloc).
// glibc's own entry points do the work. Include it in exactly one translation
// unit of a binary (it defines the functions), never in a sanitizer build.
#include <atomic>
#include <cstddef>
#include <cstdlib> // glibc declares malloc first; the definitions below follow it

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);

namespace orca::test {
inline std::atomic<long> heap_allocations{0};
} // namespace orca::test

extern "C" void* malloc(std::size_t size)
{
    orca::test::heap_allocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_malloc(size);
}

extern "C" void* calloc(std::size_t count, std::size_t size)
{
    orca::test::heap_allocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_calloc(count, size);
}

extern "C" void* realloc(void* pointer, std::size_t size)
{
    orca::test::heap_allocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_realloc(pointer, size);
}
