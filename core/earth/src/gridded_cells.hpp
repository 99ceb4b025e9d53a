#pragma once
// Internal: the cell scheme of the gridded PRP (GriddedScheme::kCells), called by gridded_prp().

#include <sailforce/earth/gridded_prp.hpp>

namespace sailforce::earth::detail {

/// gridded_prp() with quadrature.scheme() == kCells; r > R checked by the caller.
GriddedPrp gridded_prp_cells(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& n_hat_gcrf,
                             const radiation::SailResponse& response, double a_c_mps2, const GriddedExitance& exitance,
                             const GriddedQuadrature& quadrature, double earth_radius_m);

}  // namespace sailforce::earth::detail
