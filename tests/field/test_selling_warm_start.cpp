/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Selling's decomposition warm-started from another matrix's superbase (what the stencil builder does from node
// to node) equals the cold decomposition: the same weighted offsets up to order and sign, the same D.

#include <gtest/gtest.h>
#include <ompl_kef/field/Stencil.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

using namespace ompl_kef;

namespace
{
    /** The decomposition's terms with weight above \p tol as (offset normalised to a positive first non-zero
        entry, weight), sorted by offset. */
    template <int Dim>
    std::vector<std::pair<std::vector<int>, double>> terms(const field::SellingDecomposition<Dim> &dec, double tol)
    {
        std::vector<std::pair<std::vector<int>, double>> out;
        for (int t = 0; t < field::SellingDecomposition<Dim>::SIZE; ++t)
        {
            if (dec.weights[t] <= tol)
            {
                continue;
            }
            std::vector<int> e(dec.offsets[t].data(), dec.offsets[t].data() + Dim);
            const auto first = std::find_if(e.begin(), e.end(), [](int c) { return c != 0; });
            if (first != e.end() && *first < 0)
            {
                for (int &c : e)
                {
                    c = -c;
                }
            }
            out.emplace_back(e, dec.weights[t]);
        }
        std::sort(out.begin(), out.end());
        return out;
    }

    template <int Dim>
    void expectSameTerms(const field::SellingDecomposition<Dim> &a, const field::SellingDecomposition<Dim> &b,
                         double scale)
    {
        const auto ta = terms(a, 1e-12 * scale), tb = terms(b, 1e-12 * scale);
        ASSERT_EQ(ta.size(), tb.size());
        for (std::size_t i = 0; i < ta.size(); ++i)
        {
            EXPECT_EQ(ta[i].first, tb[i].first);
            EXPECT_NEAR(ta[i].second, tb[i].second, 1e-9 * scale);
        }
    }
}  // namespace

TEST(SellingWarmStart, MatchesTheColdDecompositionIn2D)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    field::SellingDecomposition<2> warm;
    ASSERT_TRUE(field::sellingDecomposition(Eigen::Matrix2d::Identity(), warm));
    int flipsSaved = 0;
    for (int trial = 0; trial < 300; ++trial)
    {
        // A slowly drifting metric (as along a grid row) with occasional jumps; condition numbers up to 1e3.
        const double angle = trial % 50 == 0 ? M_PI * uni(rng) : 0.3 * std::sin(0.05 * trial) + 0.01 * uni(rng);
        const Eigen::Matrix2d R = Eigen::Rotation2Dd(angle).toRotationMatrix();
        const Eigen::Vector2d lambda(1.0, std::pow(10.0, 1.5 + 1.5 * uni(rng)));
        const Eigen::Matrix2d D = R * lambda.asDiagonal() * R.transpose();
        field::SellingDecomposition<2> cold;
        ASSERT_TRUE(field::sellingDecomposition(D, cold));
        ASSERT_TRUE(field::sellingDecomposition(D, warm, 200, true));
        expectSameTerms(cold, warm, D.norm());
        flipsSaved += cold.iterations - warm.iterations;
        // The returned superbase is a superbase (sums to zero, unimodular) and obtuse for D.
        const auto &b = warm.superbase;
        EXPECT_TRUE((b[0] + b[1] + b[2]).isZero());
        EXPECT_EQ(std::abs(b[0][0] * b[1][1] - b[0][1] * b[1][0]), 1);
        for (int i = 0; i < 3; ++i)
        {
            const Eigen::Vector2d bi = b[i].cast<double>(), bj = b[(i + 1) % 3].cast<double>();
            EXPECT_LE(bi.dot(D * bj), 1e-12 * D.norm());
        }
    }
    EXPECT_GT(flipsSaved, 0);
}

TEST(SellingWarmStart, MatchesTheColdDecompositionIn3DAndIgnoresAnInvalidSuperbase)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    field::SellingDecomposition<3> warm;
    Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
    for (int trial = 0; trial < 200; ++trial)
    {
        for (int i = 0; i < 3; ++i)
        {
            for (int j = 0; j < 3; ++j)
            {
                A(i, j) += 0.2 * uni(rng);
            }
        }
        const Eigen::Matrix3d D = A * A.transpose() + 0.05 * Eigen::Matrix3d::Identity();
        field::SellingDecomposition<3> cold;
        ASSERT_TRUE(field::sellingDecomposition(D, cold));
        if (trial % 20 == 7)
        {
            // Not a superbase (does not sum to zero): the warm start falls back to the canonical one.
            warm.superbase[0] = Eigen::Vector3i(2, 0, 0);
        }
        ASSERT_TRUE(field::sellingDecomposition(D, warm, 200, trial > 0));
        expectSameTerms(cold, warm, D.norm());
        Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
        for (int t = 0; t < 6; ++t)
        {
            const Eigen::Vector3d e = warm.offsets[t].cast<double>();
            S += warm.weights[t] * e * e.transpose();
        }
        EXPECT_LT((S - D).norm(), 1e-9 * D.norm());
    }
}
