# ompl_kef::field: kinetic energy fields on grids: Riemannian fast marching, field queries, CSV files, and the
# geodesics of a field.
ompl_kef_add_library(field PUBLIC ompl_kef::robots)
