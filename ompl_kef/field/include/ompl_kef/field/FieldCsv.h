/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_FIELD_FIELD_CSV_H
#define OMPL_KEF_FIELD_FIELD_CSV_H

#include <iosfwd>
#include <string>

namespace ompl_kef
{
    namespace robots
    {
        class RobotModel;
    }

    namespace field
    {
        class GridField;

        /** \brief Writes a solved field as CSV, one line per node in index order (axis 0 fastest):
            `q0,...,q{d-1},U,v0,...,v{d-1},forbidden` where v = M(q)^-1 grad U(q) is the field's flow (Eq. (4)
            of the KEF paper; geodesics run along -v) from the scheme's upwind gradient at the node. U is `inf`
            at forbidden and unreached nodes, v is `nan` where it is undefined, forbidden is 1 in an obstacle.
            Comment lines first: `# kef field`, `# grid n0,n1[,n2]`, `# lower ...`, `# upper ...`,
            `# seeds q;q;...`, then \p header's lines (each prefixed "# "), then the column names.
            \param[in] model the field's robot, for M(q) */
        void writeFieldCsv(std::ostream &out, const GridField &field, const robots::RobotModel &model,
                           const std::string &header = "");

        /** \brief writeFieldCsv() into the file \p filename. \throws ompl_kef::util::Exception when it cannot be
            written. */
        void writeFieldCsv(const std::string &filename, const GridField &field, const robots::RobotModel &model,
                           const std::string &header = "");
    }  // namespace field
}  // namespace ompl_kef

#endif
