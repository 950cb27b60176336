/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_ROBOTS_SRC_URDF_DOM_PARSER_H
#define OMPL_KEF_ROBOTS_SRC_URDF_DOM_PARSER_H

#include <urdf_model/model.h>

#include <memory>
#include <string>

namespace ompl_kef
{
    namespace robots
    {
        namespace detail
        {
            /** \brief A urdfdom model that releases its links' shared_ptr cycles when it dies (urdfdom accepts a
                joint whose parent and child are the same link; found by fuzzing). Private to the robot
                library's URDF parser. */
            class ParsedUrdf
            {
            public:
                explicit ParsedUrdf(urdf::ModelInterfaceSharedPtr model) : model_(std::move(model)) {}
                ~ParsedUrdf();
                ParsedUrdf(const ParsedUrdf &) = delete;
                ParsedUrdf &operator=(const ParsedUrdf &) = delete;

                const urdf::ModelInterface &operator*() const { return *model_; }
                const urdf::ModelInterface *operator->() const { return model_.get(); }

            private:
                urdf::ModelInterfaceSharedPtr model_;
            };

            /** \brief urdfdom's model of the XML text \p xml. Every error that urdfdom logs while it parses is an
                ompl_kef::util::Exception naming \p source, also when urdfdom goes on and returns a model: it logs a
                number it cannot read (<mass value="abc"/>, a cylinder length "abc") and continues without that
                element or with 0, which would silently change the robot. One parse at a time (urdfdom reports
                through console_bridge's process-wide handler). */
            std::unique_ptr<ParsedUrdf> parseUrdfDom(const std::string &xml, const std::string &source);
        }  // namespace detail
    }      // namespace robots
}  // namespace ompl_kef

#endif
