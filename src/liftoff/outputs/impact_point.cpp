// Explicit instantiations of the analytic IIP for the two scalar types.
#include "liftoff/outputs/impact_point.hpp"

namespace liftoff::outputs {

template std::optional<ImpactPoint<double>> analytic_iip<double>(const Vec3<double>&,
                                                                 const Vec3<double>&,
                                                                 const double&,
                                                                 const earth::EarthModel&, double);
template std::optional<ImpactPoint<AD>> analytic_iip<AD>(const Vec3<AD>&, const Vec3<AD>&,
                                                         const AD&, const earth::EarthModel&,
                                                         double);
template std::optional<ImpactPoint<double>> analytic_iip_ellipsoid<double>(
    const Vec3<double>&, const Vec3<double>&, const double&, const earth::EarthModel&);
template std::optional<ImpactPoint<AD>> analytic_iip_ellipsoid<AD>(const Vec3<AD>&,
                                                                   const Vec3<AD>&, const AD&,
                                                                   const earth::EarthModel&);

}  // namespace liftoff::outputs
