/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>

#include "Json.h"

#include <cmath>

TEST(Json, ObjectInInsertionOrderWithShortestNumbers)
{
    kef::JsonObject inner;
    inner.add("U", 0.1);
    kef::JsonObject o;
    o.add("robot", "planar2")
        .add("points", 2u)
        .add("x", 1.0 / 3.0)
        .add("ok", true)
        .add("q", Eigen::Vector2d(-0.5, 2.0))
        .add("bad", std::nan(""))
        .add("trace", std::vector<std::vector<double>>{{0.0, 1.5}, {1.0, 1.25}})
        .add("inner", inner)
        .add("list", std::vector<kef::JsonObject>{inner, inner});
    EXPECT_EQ(o.str(),
              "{\"robot\": \"planar2\", \"points\": 2, \"x\": 0.3333333333333333, \"ok\": true, \"q\": [-0.5, 2], "
              "\"bad\": null, \"trace\": [[0, 1.5], [1, 1.25]], \"inner\": {\"U\": 0.1}, "
              "\"list\": [{\"U\": 0.1}, {\"U\": 0.1}]}");
}

TEST(Json, StringsAreEscaped)
{
    EXPECT_EQ(kef::jsonString("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\u0001\"");
}
