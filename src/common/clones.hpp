// Function multiversioning for the hot kernels (Monte Carlo, Allan sums): GCC compiles a function
// marked ACCELCAL_CLONES for several instruction sets and picks one at load time. The clones run
// the same operations in the same order (no contraction into FMA: -ffp-contract=off, set for every
// module in cmake/AccelcalModule.cmake), so results do not
// depend on the clone picked. Not under ThreadSanitizer: the clones' resolver runs while the
// program is loaded, before the sanitizer's runtime is up, and its instrumented code crashes.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(__SANITIZE_THREAD__)
#define ACCELCAL_CLONES __attribute__((target_clones("default", "avx2", "arch=x86-64-v4")))
#else
#define ACCELCAL_CLONES
#endif
