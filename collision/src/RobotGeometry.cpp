/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/collision/RobotGeometry.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/robots/RobotDescription.h>
#include <ompl_kef/robots/UrdfParser.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace ompl_kef
{
    namespace collision
    {
        RobotGeometry planarArmGeometry(const robots::PlanarArm &arm, double radius)
        {
            if (!std::isfinite(radius) || radius <= 0.0)
            {
                throw util::Exception("planar arm geometry", "capsule radius must be a finite number > 0");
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
                throw util::Exception(
                    where, "mesh '" + reference + "' not found (tried: " + tried + "); expected a readable mesh file");
            }

            /** \brief Meshes already loaded, by file and scale: each is loaded once. */
            using MeshCache = std::map<std::string, std::shared_ptr<const TriangleMesh>>;

            /** \brief \p value when it is finite and > 0, else throws naming \p where and \p field. */
            double positive(double value, const std::string &field, const std::string &where)
            {
                if (!std::isfinite(value) || value <= 0.0)
                {
                    std::ostringstream msg;
                    msg << field << " = " << value << "; expected a finite value > 0";
                    throw util::Exception(where, msg.str());
                }
                return value;
            }

            /** \brief The mesh of \p collision into \p shape: its file resolved, its triangles loaded (or taken from
                \p meshes). */
            void loadMeshShape(const robots::CollisionDescription &collision, const std::string &urdfFile,
                               const std::vector<std::string> &packagePath, const std::string &where, MeshCache &meshes,
                               Shape &shape)
            {
                shape.type = Shape::Type::MESH;
                shape.meshFile = resolveMesh(collision.meshFilename, urdfFile, packagePath, where);
                const Eigen::Vector3d &scale = collision.meshScale;
                std::ostringstream key;
                key << shape.meshFile << "|" << scale.transpose();
                auto it = meshes.find(key.str());
                if (it == meshes.end())
                {
                    try
                    {
                        it = meshes.emplace(key.str(), loadTriangleMesh(shape.meshFile, scale)).first;
                    }
                    catch (const util::Exception &e)
                    {
                        throw util::Exception(where, e.what());
                    }
                }
                shape.mesh = it->second;
            }

            /** \brief The shape of one collision element of the description read from \p urdfFile. */
            Shape makeShape(const robots::CollisionDescription &collision, const std::string &urdfFile,
                            const std::vector<std::string> &packagePath, const std::string &where, MeshCache &meshes)
            {
                Shape shape;
                shape.origin.linear() = collision.rotation;
                shape.origin.translation() = collision.translation;
                switch (collision.type)
                {
                    case robots::CollisionDescription::Type::BOX:
                        shape.type = Shape::Type::BOX;
                        shape.size = Eigen::Vector3d(positive(collision.size.x(), "box size x", where),
                                                     positive(collision.size.y(), "box size y", where),
                                                     positive(collision.size.z(), "box size z", where));
                        break;
                    case robots::CollisionDescription::Type::SPHERE:
                        shape.type = Shape::Type::SPHERE;
                        shape.radius = positive(collision.radius, "sphere radius", where);
                        break;
                    case robots::CollisionDescription::Type::CYLINDER:
                        shape.type = Shape::Type::CYLINDER;
                        shape.radius = positive(collision.radius, "cylinder radius", where);
                        shape.length = positive(collision.length, "cylinder length", where);
                        break;
                    case robots::CollisionDescription::Type::MESH:
                        loadMeshShape(collision, urdfFile, packagePath, where, meshes, shape);
                        break;
                }
                return shape;
            }
        }  // namespace

        RobotGeometry loadUrdfGeometry(const robots::RobotDescription &description, const robots::RobotModel &model,
                                       const std::vector<std::string> &packagePath)
        {
            RobotGeometry geometry;
            MeshCache meshes;
            for (const robots::LinkDescription &link : description.links)
            {
                const int index = model.findLink(link.name);
                if (index < 0)
                {
                    continue;
                }
                for (std::size_t c = 0; c < link.collisions.size(); ++c)
                {
                    const std::string where =
                        description.source + ": link '" + link.name + "' <collision> " + std::to_string(c + 1);
                    geometry.shapes.push_back(
                        {index, makeShape(link.collisions[c], description.source, packagePath, where, meshes)});
                }
            }
            return geometry;
        }

        RobotGeometry loadUrdfGeometry(const std::string &urdfFile, const robots::RobotModel &model,
                                       const std::vector<std::string> &packagePath)
        {
            if (!readable(urdfFile))
            {
                throw util::Exception(urdfFile, "cannot read URDF file; expected a readable URDF");
            }
            return loadUrdfGeometry(robots::parseUrdfFile(urdfFile), model, packagePath);
        }
    }  // namespace collision
}  // namespace ompl_kef
