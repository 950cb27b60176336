/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "Json.h"

#include <ompl_kef/robots/PathCsv.h>

#include <cmath>
#include <cstdio>

namespace kef
{
    std::string jsonNumber(double value)
    {
        return std::isfinite(value) ? ompl_kef::robots::formatDouble(value) : "null";
    }

    std::string jsonString(const std::string &value)
    {
        std::string out = "\"";
        for (const char c : value)
        {
            switch (c)
            {
                case '"':
                    out += "\\\"";
                    break;
                case '\\':
                    out += "\\\\";
                    break;
                case '\n':
                    out += "\\n";
                    break;
                case '\t':
                    out += "\\t";
                    break;
                case '\r':
                    out += "\\r";
                    break;
                default:
                    if (static_cast<unsigned char>(c) < 0x20)
                    {
                        char buffer[8];
                        std::snprintf(buffer, sizeof(buffer), "\\u%04x", static_cast<unsigned int>(c));
                        out += buffer;
                    }
                    else
                    {
                        out += c;
                    }
            }
        }
        return out + "\"";
    }

    namespace
    {
        template <typename Range, typename Format>
        std::string jsonArray(const Range &range, Format format)
        {
            std::string out = "[";
            bool first = true;
            for (const auto &item : range)
            {
                out += (first ? "" : ", ") + format(item);
                first = false;
            }
            return out + "]";
        }
    }  // namespace

    JsonObject &JsonObject::addRaw(const std::string &key, const std::string &json)
    {
        fields_.emplace_back(key, json);
        return *this;
    }

    JsonObject &JsonObject::add(const std::string &key, double value)
    {
        return addRaw(key, jsonNumber(value));
    }
    JsonObject &JsonObject::add(const std::string &key, int value)
    {
        return addRaw(key, std::to_string(value));
    }
    JsonObject &JsonObject::add(const std::string &key, unsigned long value)
    {
        return addRaw(key, std::to_string(value));
    }
    JsonObject &JsonObject::add(const std::string &key, bool value)
    {
        return addRaw(key, value ? "true" : "false");
    }
    JsonObject &JsonObject::add(const std::string &key, const std::string &value)
    {
        return addRaw(key, jsonString(value));
    }
    JsonObject &JsonObject::add(const std::string &key, const Eigen::VectorXd &values)
    {
        return add(key, std::vector<double>(values.data(), values.data() + values.size()));
    }
    JsonObject &JsonObject::add(const std::string &key, const std::vector<double> &values)
    {
        return addRaw(key, jsonArray(values, jsonNumber));
    }
    JsonObject &JsonObject::add(const std::string &key, const std::vector<std::vector<double>> &rows)
    {
        return addRaw(key, jsonArray(rows, [](const std::vector<double> &row) { return jsonArray(row, jsonNumber); }));
    }
    JsonObject &JsonObject::add(const std::string &key, const JsonObject &object)
    {
        return addRaw(key, object.str());
    }
    JsonObject &JsonObject::add(const std::string &key, const std::vector<JsonObject> &objects)
    {
        return addRaw(key, jsonArray(objects, [](const JsonObject &o) { return o.str(); }));
    }

    std::string JsonObject::str() const
    {
        std::string out = "{";
        bool first = true;
        for (const auto &field : fields_)
        {
            out += (first ? "" : ", ") + jsonString(field.first) + ": " + field.second;
            first = false;
        }
        return out + "}";
    }
}  // namespace kef
