# ompl_kef::base: the OMPL side: the Riemannian state space, the kinetic-energy and length objectives, the
# admissible and field heuristics, informed sampling, and the obstacle mask a validity checker fills.
ompl_kef_add_library(base PUBLIC ompl_kef::field ompl::ompl)
