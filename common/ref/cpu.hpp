// What the CPU running the reference can do, the one place that asks: for the kernels chosen at
// run time (the build targets baseline x86-64, and functions marked
// __attribute__((target("avx2"))), whose files include <immintrin.h> under GT_REF_AVX2_KERNELS,
// are taken only where cpu_has_avx2() says so), and for the llvmpipe models, whose arithmetic
// depends on what the CPU fuses.
#pragma once

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define GT_REF_AVX2_KERNELS 1
#else
#define GT_REF_AVX2_KERNELS 0
#endif

namespace gt::ref {

// AVX2 kernels are compiled in and the CPU (with the OS saving its registers) has AVX2.
inline bool cpu_has_avx2() {
#if GT_REF_AVX2_KERNELS
    static const bool avx2 = __builtin_cpu_supports("avx2");
    return avx2;
#else
    return false;
#endif
}

// Fused multiply-add in hardware (x86 FMA3; taken as given elsewhere, e.g. aarch64): llvmpipe
// compiles for the CPU it runs on, so its fmuladds fuse exactly where this says so.
inline bool cpu_has_fma() {
#if defined(__x86_64__) || defined(__i386__)
    static const bool fma = __builtin_cpu_supports("fma");
    return fma;
#else
    return true;
#endif
}

} // namespace gt::ref
