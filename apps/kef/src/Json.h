/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_KEF_JSON_H
#define OMPL_KEF_KEF_JSON_H

#include <Eigen/Core>
#include <string>
#include <vector>

namespace kef
{
    /** \brief A JSON object written in key order of insertion. Numbers use the shortest text that reads
        back as the same double (std::to_chars); a non-finite number is written as null. */
    class JsonObject
    {
    public:
        JsonObject &add(const std::string &key, double value);
        JsonObject &add(const std::string &key, int value);
        JsonObject &add(const std::string &key, unsigned long value);
        JsonObject &add(const std::string &key, unsigned int value) { return add(key, static_cast<unsigned long>(value)); }
        JsonObject &add(const std::string &key, bool value);
        JsonObject &add(const std::string &key, const std::string &value);
        JsonObject &add(const std::string &key, const char *value) { return add(key, std::string(value)); }
        JsonObject &add(const std::string &key, const Eigen::VectorXd &values);
        JsonObject &add(const std::string &key, const std::vector<double> &values);
        JsonObject &add(const std::string &key, const std::vector<std::vector<double>> &rows);
        JsonObject &add(const std::string &key, const JsonObject &object);
        JsonObject &add(const std::string &key, const std::vector<JsonObject> &objects);

        /** \brief The object as one line of JSON text. */
        std::string str() const;

    private:
        JsonObject &addRaw(const std::string &key, const std::string &json);
        std::vector<std::pair<std::string, std::string>> fields_;
    };

    /** \brief The JSON text of a number (shortest round trip; null when not finite). */
    std::string jsonNumber(double value);

    /** \brief The JSON text of a string, quoted and escaped. */
    std::string jsonString(const std::string &value);
}  // namespace kef

#endif
