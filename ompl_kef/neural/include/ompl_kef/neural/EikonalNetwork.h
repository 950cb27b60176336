/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_NEURAL_EIKONAL_NETWORK_H
#define OMPL_KEF_NEURAL_EIKONAL_NETWORK_H

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace neural
    {
        /** \brief Smooth activation of the hidden layers (the eikonal loss differentiates the network twice). */
        enum class Activation
        {
            TANH,
            SOFTPLUS,
            SILU
        };

        /** \brief Per-joint input features of each configuration: the normalised angle only, or
            [normalised q, sin q, cos q]. */
        enum class InputFeatures
        {
            JOINTS,
            JOINTS_SIN_COS
        };

        /** \brief Name of an activation as written in model files ("tanh", "softplus", "silu"). */
        std::string toString(Activation a);
        /** \brief Name of a feature set as written in model files ("joints", "joints-sin-cos"). */
        std::string toString(InputFeatures f);
        /** \brief Parses toString(Activation). \throws ompl_kef::util::Exception naming \p text. */
        Activation parseActivation(const std::string &text);
        /** \brief Parses toString(InputFeatures). \throws ompl_kef::util::Exception naming \p text. */
        InputFeatures parseInputFeatures(const std::string &text);

        /** \brief Shape of the network u_theta of Eq. (6) of the KEF paper and of its inputs. */
        struct NetworkArchitecture
        {
            /** \brief Joints per configuration n (the network reads two configurations). */
            unsigned int joints{2};
            /** \brief Width of each hidden layer. */
            std::vector<unsigned int> hidden{64, 64};
            /** \brief Hidden activation. */
            Activation activation{Activation::TANH};
            /** \brief Input features per configuration. */
            InputFeatures features{InputFeatures::JOINTS_SIN_COS};

            /** \brief Features per configuration (n or 3 n). */
            unsigned int featuresPerConfiguration() const;
            /** \brief Network input size: features of both configurations. */
            unsigned int inputSize() const { return 2 * featuresPerConfiguration(); }
            /** \brief Number of weights and biases. */
            std::size_t parameterCount() const;
            /** \brief \throws ompl_kef::util::Exception unless joints and widths are in 1..MAX_WIDTH. */
            void check() const;
        };

        /** \brief Largest layer (and input) width: query workspaces live on the stack, so that queries never
            allocate. */
        constexpr unsigned int MAX_NETWORK_WIDTH = 512;

        /** \brief Largest query workspace (doubles) of a network, EikonalNetwork::querySize(): queries keep it
            on the stack. */
        constexpr std::size_t MAX_QUERY_SCRATCH = 8192;

        /** \brief Instruction set of the query kernels in use: "avx512", "avx2" (with FMA) or "portable"; the best
            the CPU has unless the environment variable OMPL_KEF_KERNELS names one of them (read once, at the first
            query). \throws ompl_kef::util::Exception naming OMPL_KEF_KERNELS when it is unknown or the CPU lacks it. */
        const char *queryKernels();

        /** \brief The scalar MLP u_theta(x) with smooth activations, its input gradient, its forward tangent
            (directional derivative along an input direction) and the parameter gradient of
            alpha * u + beta * (grad_x u . v): the second-order term the eikonal loss of Eq. (7) needs.

            Parameters are stored in one flat vector, layer by layer: W_l (row-major, out x in) then b_l, the
            output layer last. All evaluation functions are const and use caller-provided scratch only. */
        class EikonalNetwork
        {
        public:
            /** \brief A network of \p architecture with all parameters zero. \throws on a bad architecture. */
            explicit EikonalNetwork(const NetworkArchitecture &architecture);

            /** \brief The architecture. */
            const NetworkArchitecture &architecture() const { return arch_; }

            /** \brief The flat parameter vector theta. */
            const Eigen::VectorXd &parameters() const { return theta_; }

            /** \brief Replaces theta. \throws ompl_kef::util::Exception on a size mismatch or a non-finite entry. */
            void setParameters(const Eigen::VectorXd &theta);

            /** \brief Glorot-uniform weights and zero biases from a 64-bit seed (deterministic). */
            void initialise(std::uint64_t seed);

            /** \brief Doubles of scratch that forward() and the *FromTape() passes need (a caller's buffer). */
            std::size_t scratchSize() const;

            /** \brief u(x). \p scratch holds scratchSize() doubles. Allocation-free. */
            double forward(const double *x, double *scratch) const;

            /** \brief Doubles of scratch that inputGradient() needs: scratchSize() + tapeSize(). */
            std::size_t querySize() const { return scratchSize() + tapeSize(); }

            /** \brief u(x) and grad_x u into \p gradX (inputSize() doubles); \p scratch holds querySize()
                doubles. Allocation-free. */
            double inputGradient(const double *x, double *gradX, double *scratch) const;

            /** \brief Doubles of a tape for the training passes below. */
            std::size_t tapeSize() const;

            /** \brief Forward pass that records the pre-activations and activations on \p tape; returns u(x). */
            double forwardTape(const double *x, double *tape) const;

            /** \brief grad_x u from a tape of forwardTape() into \p gradX; \p work holds scratchSize() doubles. */
            void inputGradientFromTape(const double *tape, double *gradX, double *work) const;

            /** \brief Forward tangent t = grad_x u . v along the input direction \p v (inputSize() doubles), recorded
                on the tape of forwardTape(); returns t. */
            double tangentFromTape(const double *v, double *tape) const;

            /** \brief Second-order reverse pass: adds alpha * du/dtheta + beta * dt/dtheta into \p gradTheta
                (parameterCount() doubles), with t the tangent of tangentFromTape() on \p tape. The
                dt/dtheta part differentiates the input gradient with respect to the weights (the term the
                eikonal loss of Eq. (7) needs). \p work holds scratchSize() doubles. */
            void backwardFromTape(double alpha, double beta, const double *tape, double *gradTheta, double *work) const;

            /** \brief Doubles of scratch that evaluateColumns() needs for \p columns inputs: the activations and
                activation derivatives of every hidden layer and two adjoint buffers, per column. */
            std::size_t columnScratchSize(std::size_t columns) const;

            /** \brief Which rows of grad_x u evaluateColumns() must fill. */
            enum class InputGradientRows
            {
                /** \brief Every row of every column. */
                ALL,
                /** \brief The pair layout of NeuralEnergyField, where column k < C/2 is u(a, b) and column C/2 + k
                    is u(b, a) with the inputs [features(a), features(b)] and [features(b), features(a)]: the first
                    half of the rows of the first C/2 columns and the second half of the rest, d/d features(a) in
                    both (C even). The other rows are left unspecified; the rows filled have the same bits as
                    with ALL. */
                PAIR_HALVES
            };

            /** \brief u and, when \p gradX is not null, grad_x u of \p columns inputs at once: column k of \p X
                (inputSize() x columns, column-major, contiguous) gives u[k] and column k of \p gradX (same
                shape; the rows \p rows asks for). The query path of NeuralEnergyField: matrix kernels for
                AVX-512, AVX2 + FMA or portable code, chosen once at run time, whose entries do not depend on the
                number of columns, so that a pair gives the same bits alone or in a batch. tanh comes from the
                kernels' own exp (within about 1e-16 of the training passes' Eigen formula, not bit-identical).
                \p scratch holds columnScratchSize(columns) doubles. Allocation-free. */
            void evaluateColumns(const double *X, std::size_t columns, double *u, double *gradX, double *scratch,
                                 InputGradientRows rows = InputGradientRows::ALL) const;

            /** \brief Workspace of the batched passes; columns are inputs. */
            struct BatchWorkspace
            {
                /** \brief Inputs (inputSize() x capacity); fill the first columns before batch(). */
                Eigen::MatrixXd x;
                /** \brief Input gradients of batch(..., true), one column per input. */
                Eigen::MatrixXd gradX;
                /** \brief Outputs u, one per column. */
                Eigen::RowVectorXd u;
                /** \brief Activations, their derivatives and adjoints: columnScratchSize(capacity) doubles. */
                Eigen::VectorXd scratch;
            };

            /** \brief A workspace for up to \p capacity inputs per batch() call. */
            BatchWorkspace createWorkspace(Eigen::Index capacity) const;

            /** \brief u (and grad_x u when \p gradient, the rows \p rows asks for) for the first \p columns columns
                of ws.x: evaluateColumns() on the workspace. Allocation-free. */
            void batch(BatchWorkspace &ws, Eigen::Index columns, bool gradient,
                       InputGradientRows rows = InputGradientRows::ALL) const;

        private:
            /** \brief Copies each W_l in column-major order into columnWeights_ (after theta_ changes). */
            void refreshColumnWeights();

            NetworkArchitecture arch_;
            std::vector<unsigned int> widths_;       // input, hidden..., 1
            std::vector<std::size_t> tapeOffset_;    // start of layer l on the tape
            std::vector<std::size_t> weightOffset_;  // start of W_l in theta_
            std::vector<std::size_t> biasOffset_;    // start of b_l in theta_
            Eigen::VectorXd theta_;
            std::vector<double> columnWeights_;  // W_l column-major at weightOffset_[l] (the queries' forward pass)
        };
    }  // namespace neural
}  // namespace ompl_kef

#endif
