/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */
#ifndef OMPL_KEF_TESTS_SANITIZED_BUILD_H
#define OMPL_KEF_TESTS_SANITIZED_BUILD_H

// Defines OMPL_KEF_SANITIZED in an AddressSanitizer or ThreadSanitizer build (gcc or clang): the sanitizers own
// malloc, so the allocation-counting tests do not interpose it and skip their counts.
#if defined(__has_feature)  // clang spells the sanitizer macros this way
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define OMPL_KEF_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define OMPL_KEF_SANITIZED 1
#endif

#endif
