// <immintrin.h> for the renderer's and the warp's vector code (x86-64 only).
#pragma once

#if defined(__x86_64__)
// GCC 12's AVX-512 intrinsics pass _mm512_undefined_ps() as their unused merge source, which
// -Wmaybe-uninitialized reports where they are inlined (GCC bug 105593)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
#endif
