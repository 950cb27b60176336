/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/field/FieldCsv.h>
#include <ompl_kef/field/GridField.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/Cholesky>
#include <fstream>
#include <limits>
#include <sstream>

namespace ompl_kef
{
    namespace field
    {
        void writeFieldCsv(std::ostream &out, const GridField &field, const robots::RobotModel &model,
                           const std::string &header)
        {
            const Grid &grid = field.grid();
            const unsigned int d = grid.dimension();
            using robots::formatDouble;
            out << "# kef field\n# grid ";
            for (unsigned int k = 0; k < d; ++k)
            {
                out << (k ? "," : "") << grid.count(k);
            }
            out << "\n# lower ";
            for (unsigned int k = 0; k < d; ++k)
            {
                out << (k ? "," : "") << formatDouble(grid.lower(k));
            }
            out << "\n# upper ";
            for (unsigned int k = 0; k < d; ++k)
            {
                out << (k ? "," : "") << formatDouble(grid.upper(k));
            }
            out << "\n# seeds ";
            for (std::size_t s = 0; s < field.seeds().size(); ++s)
            {
                for (unsigned int k = 0; k < d; ++k)
                {
                    out << (s || k ? (k ? "," : ";") : "") << formatDouble(field.seeds()[s].q[k]);
                }
            }
            out << "\n";
            std::istringstream lines(header);
            std::string line;
            while (std::getline(lines, line))
            {
                out << "# " << line << "\n";
            }
            for (unsigned int k = 0; k < d; ++k)
            {
                out << "q" << k << ",";
            }
            out << "U";
            for (unsigned int k = 0; k < d; ++k)
            {
                out << ",v" << k;
            }
            out << ",forbidden\n";
            auto data = model.createData();
            Eigen::VectorXd g(d), v(d);
            for (std::size_t i = 0; i < grid.size(); ++i)
            {
                const Eigen::VectorXd q = grid.point(i);
                for (unsigned int k = 0; k < d; ++k)
                {
                    out << formatDouble(q[k]) << ",";
                }
                const double u = field.nodeValues()[i];
                out << formatDouble(u);
                if (field.nodeGradient(i, g))
                {
                    v = robots::computeMassMatrix(model, *data, q).ldlt().solve(g);
                }
                else
                {
                    v.setConstant(std::numeric_limits<double>::quiet_NaN());
                }
                for (unsigned int k = 0; k < d; ++k)
                {
                    out << "," << formatDouble(v[k]);
                }
                out << "," << (field.isForbidden(i) ? 1 : 0) << "\n";
            }
        }

        void writeFieldCsv(const std::string &filename, const GridField &field, const robots::RobotModel &model,
                           const std::string &header)
        {
            std::ofstream out(filename);
            if (!out)
            {
                throw util::Exception("field CSV '" + filename + "'", "cannot be opened for writing");
            }
            writeFieldCsv(out, field, model, header);
            out.flush();
            if (!out)
            {
                throw util::Exception("field CSV '" + filename + "'", "write failed");
            }
        }
    }  // namespace field
}  // namespace ompl_kef
