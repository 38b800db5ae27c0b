// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// VSR_MULTIVERSION: compile a hot loop twice on x86-64 — for AVX2 and for the baseline — and
/// use the version the running CPU supports, chosen once when the library loads (GCC/Clang
/// `target_clones`, resolved through an ELF ifunc). On other targets (ARM, ...) it expands to
/// nothing and the loop is compiled once for the target's own vector unit. Put it on small
/// free functions holding vectorisable loops; callers need not know.
#pragma once

#if defined(__x86_64__) && defined(__ELF__) && (defined(__GNUC__) || defined(__clang__))
#define VSR_MULTIVERSION __attribute__((target_clones("avx2", "default")))
#else
#define VSR_MULTIVERSION
#endif
