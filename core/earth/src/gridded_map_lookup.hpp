#pragma once
// Internal: the inlined map look-up of the gridded quadratures (same index rules as EarthMap).

#include <sailforce/earth/gridded_prp.hpp>

#include <algorithm>
#include <cmath>

namespace sailforce::earth::detail {

// Inlined map look-up, identical in its index rules to EarthMap::value (wrap in longitude,
// clamp at the outer row centres), with the time blend of the stored month pair.
struct MapLookup {
  const float* d = nullptr;
  double w1 = 0, lat0 = 0, lon0 = 0, inv_dlat = 0, inv_dlon = 0, inv_nlon = 0;
  int nlat = 0, nlon = 0;
  bool bilinear = true;

  MapLookup() = default;
  MapLookup(const PairedMonthMap& m, const MonthBlend& b)
      : d(m.pair_data(b.month0)),
        w1(b.weight1),
        lat0(m.lat0_deg()),
        lon0(m.lon0_deg()),
        inv_dlat(m.inv_dlat_deg()),
        inv_dlon(m.inv_dlon_deg()),
        inv_nlon(1.0 / m.nlon()),
        nlat(m.nlat()),
        nlon(m.nlon()),
        bilinear(m.spatial_interpolation() == SpatialInterpolation::kBilinear) {}

  bool same_grid(const MapLookup& o) const {
    return nlat == o.nlat && nlon == o.nlon && lat0 == o.lat0 && lon0 == o.lon0 && inv_dlat == o.inv_dlat &&
           inv_dlon == o.inv_dlon;
  }

  double at(long k) const {
    const double v0 = d[2 * k], v1 = d[2 * k + 1];
    return v0 + w1 * (v1 - v0);
  }

  double operator()(double lat_deg, double lon_deg) const {
    double fr = (lat_deg - lat0) * inv_dlat;
    double fc = (lon_deg - lon0) * inv_dlon;
    // lon_deg comes from atan2 ∈ [−180°, 180°], so one conditional wrap suffices; the floor
    // form handles any other caller.
    if (fc < 0.0) fc += nlon;
    if (!(fc >= 0.0 && fc < nlon)) fc -= nlon * std::floor(fc * inv_nlon);  // [0, nlon]
    if (!bilinear) {
      fr = std::clamp(fr, -1.0, static_cast<double>(nlat));
      const int r = std::clamp(static_cast<int>(std::floor(fr + 0.5)), 0, nlat - 1);
      int c = static_cast<int>(std::floor(fc + 0.5));
      if (c >= nlon) c -= nlon;
      return at(static_cast<long>(r) * nlon + c);
    }
    fr = std::clamp(fr, 0.0, static_cast<double>(nlat - 1));
    int r0 = static_cast<int>(fr);
    if (r0 >= nlat - 1) r0 = nlat > 1 ? nlat - 2 : 0;
    const int r1 = nlat > 1 ? r0 + 1 : 0;
    const double wr = nlat > 1 ? fr - r0 : 0.0;
    int c0 = static_cast<int>(fc);
    if (c0 >= nlon) c0 = nlon - 1;
    const int c1 = c0 + 1 == nlon ? 0 : c0 + 1;
    const double wc = fc - c0;
    const long a = static_cast<long>(r0) * nlon, b = static_cast<long>(r1) * nlon;
    return (1.0 - wr) * ((1.0 - wc) * at(a + c0) + wc * at(a + c1)) + wr * ((1.0 - wc) * at(b + c0) + wc * at(b + c1));
  }
};

}  // namespace sailforce::earth::detail
