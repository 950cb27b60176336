/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "DenseKernels.h"

#include <ompl_kef/Exception.h>

#include <cstdlib>
#include <cstring>
#include <string>

// The kernels are written once on GCC vector types of eight doubles; each target below compiles them to its
// instruction set (one zmm register, two ymm or four xmm registers per pack). Every output entry is a sum over k
// in increasing order, acc = a * b + acc, the same in the vector lanes and in the scalar remainder rows (the
// file is built so that each lane expression is one fused multiply-add where the target has FMA, see
// ompl_kef/CMakeLists.txt, and the remainder rows fuse explicitly there): blocking never changes a result, so a
// caller may compute any run of rows (QueryKernels.PairHalvesGiveTheSameBitsInTheRowsTheyFill checks it).

#define OMPL_KEF_INLINE inline __attribute__((always_inline))

namespace ompl_kef
{
    namespace field
    {
        namespace kernels
        {
            namespace
            {
                constexpr int PACK = 8;
                typedef double Pack __attribute__((vector_size(PACK * sizeof(double))));
                typedef long long IntPack __attribute__((vector_size(PACK * sizeof(long long))));

                OMPL_KEF_INLINE Pack load(const double *p)
                {
                    Pack v;
                    std::memcpy(&v, p, sizeof v);
                    return v;
                }

                OMPL_KEF_INLINE void store(double *p, const Pack &v)
                {
                    std::memcpy(p, &v, sizeof v);
                }

                template <class To, class From>
                OMPL_KEF_INLINE To bitCast(const From &from)
                {
                    static_assert(sizeof(To) == sizeof(From), "same size");
                    To to;
                    std::memcpy(&to, &from, sizeof to);
                    return to;
                }

                OMPL_KEF_INLINE Pack splat(double x)
                {
                    return Pack{} + x;
                }

                /** MP packs of rows (8 MP rows) x NC columns of Y = A B (+ bias). */
                template <int MP, int NC>
                OMPL_KEF_INLINE void block(const double *A, std::ptrdiff_t lda, const double *B, std::ptrdiff_t ldb,
                                           double *Y, std::ptrdiff_t ldy, int K, const double *bias)
                {
                    Pack acc[MP][NC];
                    for (int p = 0; p < MP; ++p)
                    {
                        const Pack b0 = bias != nullptr ? load(bias + p * PACK) : Pack{};
                        for (int j = 0; j < NC; ++j)
                        {
                            acc[p][j] = b0;
                        }
                    }
                    for (int k = 0; k < K; ++k)
                    {
                        Pack a[MP];
                        for (int p = 0; p < MP; ++p)
                        {
                            a[p] = load(A + k * lda + p * PACK);
                        }
                        for (int j = 0; j < NC; ++j)
                        {
                            const double bkj = B[k + j * ldb];
                            for (int p = 0; p < MP; ++p)
                            {
                                acc[p][j] = a[p] * bkj + acc[p][j];
                            }
                        }
                    }
                    for (int j = 0; j < NC; ++j)
                    {
                        for (int p = 0; p < MP; ++p)
                        {
                            store(Y + j * ldy + p * PACK, acc[p][j]);
                        }
                    }
                }

                /** Rows not filling a pack, one scalar sum each, in the order of the vector lanes and with their
                    arithmetic: with FUSED (the FMA targets, whose lanes fuse a * b + acc) an explicit fused
                    multiply-add, since GCC's vectoriser otherwise splits the scalar loop into vector products and
                    in-order additions (two roundings where the lanes have one); without, a * b + s as the lanes. */
                template <bool FUSED>
                OMPL_KEF_INLINE void remainderRows(const double *A, std::ptrdiff_t lda, const double *B,
                                                   std::ptrdiff_t ldb, double *Y, std::ptrdiff_t ldy, int rows, int K,
                                                   int C, const double *bias)
                {
                    for (int j = 0; j < C; ++j)
                    {
                        for (int r = 0; r < rows; ++r)
                        {
                            double s = bias != nullptr ? bias[r] : 0.0;
                            for (int k = 0; k < K; ++k)
                            {
                                s = FUSED ? __builtin_fma(A[r + k * lda], B[k + j * ldb], s)
                                          : A[r + k * lda] * B[k + j * ldb] + s;
                            }
                            Y[r + j * ldy] = s;
                        }
                    }
                }

                /** NC columns of Y: row blocks of MP packs, then single packs, then scalar rows. */
                template <int MP, int NC, bool FUSED>
                OMPL_KEF_INLINE void columns(const double *A, std::ptrdiff_t lda, const double *B, std::ptrdiff_t ldb,
                                             double *Y, std::ptrdiff_t ldy, int m, int K, const double *bias)
                {
                    int i = 0;
                    for (; i + MP * PACK <= m; i += MP * PACK)
                    {
                        block<MP, NC>(A + i, lda, B, ldb, Y + i, ldy, K, bias != nullptr ? bias + i : nullptr);
                    }
                    for (; i + PACK <= m; i += PACK)
                    {
                        block<1, NC>(A + i, lda, B, ldb, Y + i, ldy, K, bias != nullptr ? bias + i : nullptr);
                    }
                    if (i < m)
                    {
                        remainderRows<FUSED>(A + i, lda, B, ldb, Y + i, ldy, m - i, K, NC,
                                             bias != nullptr ? bias + i : nullptr);
                    }
                }

                /** Column blocks of NC with MP packs of rows; the last one to three columns with MPN packs (a single
                    query has two columns: more rows per block keep enough independent sums in flight). */
                template <int MP, int NC, int MPN, bool FUSED>
                OMPL_KEF_INLINE void multiplyBlocked(const double *A, std::ptrdiff_t lda, const double *B,
                                                     std::ptrdiff_t ldb, double *Y, std::ptrdiff_t ldy, int m, int K,
                                                     int C, const double *bias)
                {
                    int j = 0;
                    for (; j + NC <= C; j += NC)
                    {
                        columns<MP, NC, FUSED>(A, lda, B + j * ldb, ldb, Y + j * ldy, ldy, m, K, bias);
                    }
                    for (; j + 2 <= C; j += 2)
                    {
                        columns<MPN, 2, FUSED>(A, lda, B + j * ldb, ldb, Y + j * ldy, ldy, m, K, bias);
                    }
                    for (; j < C; ++j)
                    {
                        columns<MPN, 1, FUSED>(A, lda, B + j * ldb, ldb, Y + j * ldy, ldy, m, K, bias);
                    }
                }

                /** tanh z = 1 - 2 / (exp(2 z) + 1), exp by 2^n times a degree-12 Taylor polynomial on
                    |r| <= ln(2) / 2 (truncation below 2e-16); 2 z is clamped to [-40, 40], where tanh is +-1 in
                    double precision. */
                OMPL_KEF_INLINE Pack tanhPack(Pack z)
                {
                    Pack x = 2.0 * z;
                    x = x > splat(40.0) ? splat(40.0) : x;
                    x = x < splat(-40.0) ? splat(-40.0) : x;
                    const Pack magic = splat(6755399441055744.0);  // 1.5 * 2^52: adding it rounds to an integer
                    const Pack t = x * 1.4426950408889634 + magic;
                    const Pack n = t - magic;
                    // r = x - n ln 2 in two parts (Cody-Waite; n ln2_hi is exact for |n| <= 58).
                    const Pack r = (x - n * 0.693145751953125) - n * 1.42860682030941723212e-6;
                    Pack p = splat(1.0 / 479001600.0);
                    p = p * r + 1.0 / 39916800.0;
                    p = p * r + 1.0 / 3628800.0;
                    p = p * r + 1.0 / 362880.0;
                    p = p * r + 1.0 / 40320.0;
                    p = p * r + 1.0 / 5040.0;
                    p = p * r + 1.0 / 720.0;
                    p = p * r + 1.0 / 120.0;
                    p = p * r + 1.0 / 24.0;
                    p = p * r + 1.0 / 6.0;
                    p = p * r + 0.5;
                    p = p * r + 1.0;
                    p = p * r + 1.0;
                    // 2^n from the integer in t's low mantissa bits.
                    const IntPack e = ((bitCast<IntPack>(t) - bitCast<IntPack>(magic)) + 1023) << 52;
                    const Pack ex = p * bitCast<Pack>(e);
                    return 1.0 - 2.0 / (ex + 1.0);
                }

                OMPL_KEF_INLINE void tanhColumns(double *Z, double *D, std::ptrdiff_t ld, int m, int C)
                {
                    for (int j = 0; j < C; ++j)
                    {
                        double *z = Z + j * ld;
                        double *d = D != nullptr ? D + j * ld : nullptr;
                        int i = 0;
                        for (; i + PACK <= m; i += PACK)
                        {
                            const Pack h = tanhPack(load(z + i));
                            store(z + i, h);
                            if (d != nullptr)
                            {
                                store(d + i, 1.0 - h * h);
                            }
                        }
                        if (i < m)
                        {
                            // The last entries go through the same pack (padded), so every entry has one formula.
                            double buffer[PACK] = {};
                            std::memcpy(buffer, z + i, sizeof(double) * static_cast<std::size_t>(m - i));
                            const Pack h = tanhPack(load(buffer));
                            store(buffer, h);
                            std::memcpy(z + i, buffer, sizeof(double) * static_cast<std::size_t>(m - i));
                            if (d != nullptr)
                            {
                                store(buffer, 1.0 - h * h);
                                std::memcpy(d + i, buffer, sizeof(double) * static_cast<std::size_t>(m - i));
                            }
                        }
                    }
                }

                using MultiplyFn = void (*)(const double *, std::ptrdiff_t, const double *, std::ptrdiff_t, double *,
                                            std::ptrdiff_t, int, int, int, const double *);
                using TanhFn = void (*)(double *, double *, std::ptrdiff_t, int, int);

                void multiplyPortable(const double *A, std::ptrdiff_t lda, const double *B, std::ptrdiff_t ldb,
                                      double *Y, std::ptrdiff_t ldy, int m, int K, int C, const double *bias)
                {
                    multiplyBlocked<1, 2, 1, false>(A, lda, B, ldb, Y, ldy, m, K, C, bias);
                }

                void tanhPortable(double *Z, double *D, std::ptrdiff_t ld, int m, int C)
                {
                    tanhColumns(Z, D, ld, m, C);
                }

                struct Implementation
                {
                    MultiplyFn multiply;
                    TanhFn tanh;
                    const char *name;
                };

#if defined(__GNUC__) && defined(__x86_64__)
#define OMPL_KEF_AVX2 __attribute__((target("avx2,fma")))
#define OMPL_KEF_AVX512 __attribute__((target("avx512f,avx512dq,avx512vl,avx2,fma")))
                // AVX2: a pack is two ymm registers; 8 x 4 blocks keep 8 sums in flight (16 registers in all).
                OMPL_KEF_AVX2 void multiplyAvx2(const double *A, std::ptrdiff_t lda, const double *B,
                                                std::ptrdiff_t ldb, double *Y, std::ptrdiff_t ldy, int m, int K, int C,
                                                const double *bias)
                {
                    multiplyBlocked<1, 4, 2, true>(A, lda, B, ldb, Y, ldy, m, K, C, bias);
                }

                OMPL_KEF_AVX2 void tanhAvx2(double *Z, double *D, std::ptrdiff_t ld, int m, int C)
                {
                    tanhColumns(Z, D, ld, m, C);
                }

                // AVX-512: a pack is one zmm register; 16 x 4 blocks keep 8 sums in flight, 32 x 2 blocks too.
                OMPL_KEF_AVX512 void multiplyAvx512(const double *A, std::ptrdiff_t lda, const double *B,
                                                    std::ptrdiff_t ldb, double *Y, std::ptrdiff_t ldy, int m, int K,
                                                    int C, const double *bias)
                {
                    multiplyBlocked<2, 4, 4, true>(A, lda, B, ldb, Y, ldy, m, K, C, bias);
                }

                OMPL_KEF_AVX512 void tanhAvx512(double *Z, double *D, std::ptrdiff_t ld, int m, int C)
                {
                    tanhColumns(Z, D, ld, m, C);
                }
#endif

                bool cpuHas(const char *name)
                {
#if defined(__GNUC__) && defined(__x86_64__)
                    if (std::strcmp(name, "avx512") == 0)
                    {
                        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                               __builtin_cpu_supports("avx512vl");
                    }
                    if (std::strcmp(name, "avx2") == 0)
                    {
                        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
                    }
#endif
                    return std::strcmp(name, "portable") == 0;
                }

                Implementation byName(const char *name)
                {
#if defined(__GNUC__) && defined(__x86_64__)
                    if (std::strcmp(name, "avx512") == 0)
                    {
                        return {multiplyAvx512, tanhAvx512, "avx512"};
                    }
                    if (std::strcmp(name, "avx2") == 0)
                    {
                        return {multiplyAvx2, tanhAvx2, "avx2"};
                    }
#endif
                    return {multiplyPortable, tanhPortable, "portable"};
                }

                /** The best the CPU has, or the one OMPL_KEF_KERNELS names (tests run each; a way to rule the
                    kernels out when chasing a numerical difference). */
                const Implementation &chosen()
                {
                    static const Implementation implementation = []() -> Implementation
                    {
                        const char *requested = std::getenv("OMPL_KEF_KERNELS");
                        if (requested != nullptr && *requested != '\0')
                        {
                            if (std::strcmp(requested, "avx512") != 0 && std::strcmp(requested, "avx2") != 0 &&
                                std::strcmp(requested, "portable") != 0)
                            {
                                throw Exception(std::string("OMPL_KEF_KERNELS '") + requested + "'",
                                                "unknown; expected avx512, avx2 or portable");
                            }
                            if (!cpuHas(requested))
                            {
                                throw Exception(std::string("OMPL_KEF_KERNELS '") + requested + "'",
                                                "not supported by this CPU; expected one it has, or unset");
                            }
                            return byName(requested);
                        }
                        for (const char *name : {"avx512", "avx2"})
                        {
                            if (cpuHas(name))
                            {
                                return byName(name);
                            }
                        }
                        return byName("portable");
                    }();
                    return implementation;
                }
            }  // namespace

            void multiply(const double *A, std::ptrdiff_t lda, const double *B, std::ptrdiff_t ldb, double *Y,
                          std::ptrdiff_t ldy, int m, int K, int C, const double *bias)
            {
                chosen().multiply(A, lda, B, ldb, Y, ldy, m, K, C, bias);
            }

            void tanhInPlace(double *Z, double *D, std::ptrdiff_t ld, int m, int C)
            {
                chosen().tanh(Z, D, ld, m, C);
            }

            const char *implementation()
            {
                return chosen().name;
            }
        }  // namespace kernels
    }      // namespace field
}  // namespace ompl_kef
