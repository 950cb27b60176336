/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/collision/RobotGeometry.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "UrdfDomParser.h"

namespace ompl_kef
{
    namespace collision
    {
        RobotGeometry planarArmGeometry(const robots::PlanarArm &arm, double radius)
        {
            if (!std::isfinite(radius) || radius <= 0.0)
            {
                throw Exception("planar arm geometry", "capsule radius must be a finite number > 0");
            }
            RobotGeometry geometry;
            for (std::size_t i = 0; i < arm.links().size(); ++i)
            {
                Shape capsule;
                capsule.type = Shape::Type::CAPSULE;
                capsule.radius = radius;
                capsule.length = arm.links()[i].length;
                // Capsule axis is local z: turn z onto the link's x axis, centre it on the segment.
                capsule.origin.linear() = Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
                capsule.origin.translation() = Eigen::Vector3d(0.5 * capsule.length, 0.0, 0.0);
                geometry.shapes.push_back({static_cast<int>(i), capsule});
            }
            return geometry;
        }

        namespace
        {
            bool readable(const std::string &path)
            {
                return static_cast<bool>(std::ifstream(path));
            }

            std::string folderOf(const std::string &file)
            {
                const auto slash = file.find_last_of('/');
                return slash == std::string::npos ? "." : (slash == 0 ? "/" : file.substr(0, slash));
            }

            /** \brief The file a URDF mesh reference names, or throws naming what was tried. */
            std::string resolveMesh(const std::string &reference, const std::string &urdfFile,
                                    const std::vector<std::string> &packagePath, const std::string &where)
            {
                const std::string base = folderOf(urdfFile);
                std::vector<std::string> candidates;
                const std::string package = "package://";
                const std::string fileScheme = "file://";
                if (reference.compare(0, package.size(), package) == 0)
                {
                    const std::string rest = reference.substr(package.size());
                    const auto slash = rest.find('/');
                    const std::string relative = slash == std::string::npos ? rest : rest.substr(slash + 1);
                    for (const std::string &dir : packagePath)
                    {
                        candidates.push_back(dir + "/" + rest);
                    }
                    candidates.push_back(base + "/" + relative);
                    candidates.push_back(base + "/../" + relative);
                }
                else if (reference.compare(0, fileScheme.size(), fileScheme) == 0)
                {
                    candidates.push_back(reference.substr(fileScheme.size()));
                }
                else if (!reference.empty() && reference[0] == '/')
                {
                    candidates.push_back(reference);
                }
                else
                {
                    candidates.push_back(base + "/" + reference);
                }
                for (const std::string &c : candidates)
                {
                    if (readable(c))
                    {
                        return c;
                    }
                }
                std::string tried;
                for (const std::string &c : candidates)
                {
                    tried += (tried.empty() ? "" : ", ") + c;
                }
                throw Exception(where, "mesh '" + reference + "' not found (tried: " + tried +
                                           "); expected a readable mesh file");
            }
        }  // namespace

        RobotGeometry loadUrdfGeometry(const std::string &urdfFile, const robots::RobotModel &model,
                                       const std::vector<std::string> &packagePath)
        {
            std::ifstream in(urdfFile);
            if (!in)
            {
                throw Exception(urdfFile, "cannot read URDF file; expected a readable URDF");
            }
            std::ostringstream xml;
            xml << in.rdbuf();
            // urdfdom's errors are refused, also those it goes on after (a collision geometry with a number it
            // cannot read is dropped from the model, and the link would collide with nothing).
            const std::unique_ptr<robots::detail::ParsedUrdf> parsed =
                robots::detail::parseUrdfDom(xml.str(), urdfFile);
            const urdf::ModelInterface &urdfModel = **parsed;
            RobotGeometry geometry;
            std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes;  // each file loaded once
            std::vector<urdf::LinkSharedPtr> links;
            urdfModel.getLinks(links);
            for (const urdf::LinkSharedPtr &link : links)
            {
                const int index = model.findLink(link->name);
                if (index < 0)
                {
                    continue;
                }
                for (std::size_t c = 0; c < link->collision_array.size(); ++c)
                {
                    const urdf::CollisionSharedPtr &collision = link->collision_array[c];
                    const std::string where =
                        urdfFile + ": link '" + link->name + "' <collision> " + std::to_string(c + 1);
                    if (!collision || !collision->geometry)
                    {
                        throw Exception(where, "has no <geometry>; expected box, sphere, cylinder or mesh");
                    }
                    Shape shape;
                    const urdf::Pose &pose = collision->origin;
                    double qx, qy, qz, qw;
                    pose.rotation.getQuaternion(qx, qy, qz, qw);
                    shape.origin.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
                    shape.origin.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
                    auto positive = [&](double value, const std::string &field) {
                        if (!std::isfinite(value) || value <= 0.0)
                        {
                            std::ostringstream msg;
                            msg << field << " = " << value << "; expected a finite value > 0";
                            throw Exception(where, msg.str());
                        }
                        return value;
                    };
                    switch (collision->geometry->type)
                    {
                        case urdf::Geometry::BOX:
                        {
                            const auto &b = static_cast<const urdf::Box &>(*collision->geometry);
                            shape.type = Shape::Type::BOX;
                            shape.size = Eigen::Vector3d(positive(b.dim.x, "box size x"), positive(b.dim.y, "box size y"),
                                                         positive(b.dim.z, "box size z"));
                            break;
                        }
                        case urdf::Geometry::SPHERE:
                        {
                            shape.type = Shape::Type::SPHERE;
                            shape.radius = positive(static_cast<const urdf::Sphere &>(*collision->geometry).radius,
                                                    "sphere radius");
                            break;
                        }
                        case urdf::Geometry::CYLINDER:
                        {
                            const auto &cy = static_cast<const urdf::Cylinder &>(*collision->geometry);
                            shape.type = Shape::Type::CYLINDER;
                            shape.radius = positive(cy.radius, "cylinder radius");
                            shape.length = positive(cy.length, "cylinder length");
                            break;
                        }
                        case urdf::Geometry::MESH:
                        {
                            const auto &m = static_cast<const urdf::Mesh &>(*collision->geometry);
                            shape.type = Shape::Type::MESH;
                            shape.meshFile = resolveMesh(m.filename, urdfFile, packagePath, where);
                            const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
                            std::ostringstream key;
                            key << shape.meshFile << "|" << scale.transpose();
                            auto it = meshes.find(key.str());
                            if (it == meshes.end())
                            {
                                try
                                {
                                    it = meshes.emplace(key.str(), loadTriangleMesh(shape.meshFile, scale)).first;
                                }
                                catch (const Exception &e)
                                {
                                    throw Exception(where, e.what());
                                }
                            }
                            shape.mesh = it->second;
                            break;
                        }
                    }
                    geometry.shapes.push_back({index, shape});
                }
            }
            return geometry;
        }
    }  // namespace collision
}  // namespace ompl_kef
