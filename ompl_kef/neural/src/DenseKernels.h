/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_SRC_NEURAL_DENSE_KERNELS_H
#define OMPL_KEF_SRC_NEURAL_DENSE_KERNELS_H

#include <cstddef>

namespace ompl_kef
{
    namespace neural
    {
        /** Dense kernels of the neural field's queries (internal). All matrices are column-major with a leading
            dimension (ld) of at least their row count. One implementation is chosen once at run time: AVX-512
            (x86-64 with avx512f), AVX2 + FMA, or portable code; within one process the result of every entry
            does not depend on the blocking, so a query gives the same bits whether it runs alone or in a
            batch. */
        namespace kernels
        {
            /** Y = A B (+ bias, one entry per row of Y when \p bias is not null), A m x K, B K x C, Y m x C. */
            void multiply(const double *A, std::ptrdiff_t lda, const double *B, std::ptrdiff_t ldb, double *Y,
                          std::ptrdiff_t ldy, int m, int K, int C, const double *bias);

            /** In place over the m x C block \p Z (leading dimension \p ld): Z = tanh(Z), and D = 1 - tanh^2 when
                \p D (same shape and leading dimension) is not null. Relative error about 1e-16 of tanh's
                complement 1 - |tanh|, the formula 1 - 2 / (exp(2 z) + 1). */
            void tanhInPlace(double *Z, double *D, std::ptrdiff_t ld, int m, int C);

            /** In place over the m x C block \p Z as tanhInPlace(): Z = silu(Z) = Z / (1 + exp(-Z)), and
                D = silu'(Z) = s + Z s (1 - s), s = 1 / (1 + exp(-Z)), when \p D is not null. Within a few ulps of
                the same formulas with std::exp. */
            void siluInPlace(double *Z, double *D, std::ptrdiff_t ld, int m, int C);

            /** sin and cos of \p count values, within an ulp of the correctly rounded ones (fdlibm's polynomials
                after a three-part reduction by pi/2; beyond |x| = 1e5, and for infinities and NaN, std::sin and
                std::cos). An entry gets the same bits wherever it stands among the values. */
            void sinCos(const double *x, double *sinX, double *cosX, int count);

            /** Name of the implementation in use: "avx512", "avx2" or "portable" (the best the CPU has, unless the
                environment variable OMPL_KEF_KERNELS names one). \throws ompl_kef::util::Exception when
                OMPL_KEF_KERNELS names an unknown implementation or one the CPU lacks (so does every kernel). */
            const char *implementation();
        }  // namespace kernels
    }      // namespace neural
}  // namespace ompl_kef

#endif
