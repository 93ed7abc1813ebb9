# The flow solver (docs/theory/flow-numerics.md): ideal gas and states (paper Eq. 1-3), the five
# inviscid flux schemes, flux Jacobians, limiters and boundary states (mostly header-only, so that
# the edge loops inline them); gradients and limiter fields on the median dual; the residual,
# LU-SGS, SGS and the solver's stages; transport properties, the viscous residual and the
# Spalart-Allmaras and SST-2003 residuals, implicit sweeps and equations (state and stages).
add_library(mtsflow_flow boundary_state.cpp flux_scheme.cpp gradient.cpp limiter_field.cpp)
target_sources(mtsflow_flow PRIVATE flow_geometry.cpp flow_solver.cpp forces.cpp lusgs.cpp residual.cpp
               line_sgs.cpp sgs.cpp transport.cpp turbulence_sa_residual.cpp
               turbulence_sa_equations.cpp turbulence_sst_equations.cpp turbulence_sst_residual.cpp
               viscous_residual.cpp)
target_link_libraries(mtsflow_flow PUBLIC mtsflow_engine PRIVATE fmt::fmt mtsflow_options)
