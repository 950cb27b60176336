/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "Command.h"

#include <iostream>

int main(int argc, char **argv)
{
    return kef::runKef(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
}
